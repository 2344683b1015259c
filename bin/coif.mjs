#!/usr/bin/env node
// Runs the TypeScript CLI through tsx, so `coif` works without a build step.
import { register } from 'tsx/esm/api';

register();
const { main } = await import('../src/cli/main.ts');
process.exitCode = await main(process.argv.slice(2));
