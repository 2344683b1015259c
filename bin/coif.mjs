#!/usr/bin/env node
// Runs the TypeScript CLI through tsx, so `coif` works without a build step.
import { register } from 'tsx/esm/api';

register();
const { main, reportFailure } = await import('../src/cli/main.ts');
// An error outside main's own await (a socket's or a child's, after it returned) is reported as main reports its own.
process.on('uncaughtException', (e) => process.exit(reportFailure(e)));
process.on('unhandledRejection', (e) => process.exit(reportFailure(e)));
// `coif … | head` closes the pipe early: that is not an error.
process.stdout.on('error', (e) => { if (e.code === 'EPIPE') process.exit(0); else throw e; });
process.exitCode = await main(process.argv.slice(2));
