/** The `coif` command: dispatches to its subcommands, loading only the one it runs (a command's modules take most of a start). */
import { regrowOverThreads } from './regrowth-threads.ts';
import { UsageError } from './usage-error.ts';

type Print = (line: string) => void;
/** A command: its one-line summary, and its module's run function (exit code) and usage text. */
interface Command { summary: string; load: () => Promise<{ run: (argv: string[], print: Print, warn: Print) => Promise<number>; usage: string }> }

const COMMANDS: Record<string, Command> = {
  model: { summary: 'grow the default hairstyle and print its statistics', load: async () => { const m = await import('./model-command.ts'); return { run: async (a, p) => { await m.modelCommand(a, p); return 0; }, usage: m.MODEL_USAGE }; } },
  apply: { summary: 'replay a style document and print statistics of the result', load: async () => { const m = await import('./apply-command.ts'); return { run: async (a, p) => { await m.applyCommand(a, p); return 0; }, usage: m.APPLY_USAGE }; } },
  render: { summary: 'render the default hair or a style document to a PNG', load: async () => { const m = await import('./render-command.ts'); return { run: async (a, p, w) => { await m.renderCommand(a, p, w); return 0; }, usage: m.RENDER_USAGE }; } },
  export: { summary: 'write a style\'s hair for Blender, Unreal, Houdini or research tools', load: async () => { const m = await import('./export-command.ts'); return { run: async (a, p, w) => { await m.exportCommand(a, p, w); return 0; }, usage: m.EXPORT_USAGE }; } },
  import: { summary: 'start a style from another tool\'s strands', load: async () => { const m = await import('./import-command.ts'); return { run: async (a, p, w) => { await m.importCommand(a, p, w); return 0; }, usage: m.IMPORT_USAGE }; } },
  simulate: { summary: 'bake a style\'s hair moving with a turning head into animated Alembic', load: async () => { const m = await import('./simulate-command.ts'); return { run: async (a, p) => { await m.simulateCommand(a, p); return 0; }, usage: m.SIMULATE_USAGE }; } },
  dataset: { summary: 'make many hairstyles drawn from a recipe (strands, renders, orientation maps), here or on a Ray cluster', load: async () => { const m = await import('./dataset-command.ts'); return { run: (a, p) => m.datasetCommand(a, p, (text) => process.stderr.write(text)), usage: m.DATASET_USAGE }; } },
  bridge: { summary: 'relay OpenTrack\'s poses to the app\'s tracker relay', load: async () => { const m = await import('./bridge-command.ts'); return { run: (a, p, w) => m.bridgeCommand(a, p, w), usage: m.BRIDGE_USAGE }; } },
};

/** The whole usage: every command's, so every module (only `coif --help` needs them all). */
async function usage(): Promise<string> {
  const names = Object.keys(COMMANDS), width = Math.max(...names.map((n) => n.length));
  const texts = await Promise.all(names.map(async (n) => (await COMMANDS[n].load()).usage));
  return `usage: coif <command> [options]
commands:
${names.map((n) => `  ${n.padEnd(width)} ${COMMANDS[n].summary}`).join('\n')}

${texts.join('\n\n')}

Every failure prints one "coif: …" line and exits with 1 (2 for a mistake in the options);
COIF_DEBUG=1 also prints the stack.`;
}

export async function main(argv: string[]): Promise<number> {
  const print = (line: string) => process.stdout.write(line + '\n');
  const warn = (line: string) => process.stderr.write(line + '\n');
  const [command, ...rest] = argv;
  // These grow or style hair: its strands regrow over a thread per core.
  if (command === 'model' || command === 'apply' || command === 'export' || command === 'import' || command === 'render') regrowOverThreads();
  const known = command !== undefined && Object.hasOwn(COMMANDS, command);
  try {
    if (known) return await (await COMMANDS[command].load()).run(rest, print, warn);
    if (command === undefined || command === '--help' || command === '-h' || command === 'help') { print(await usage()); return command === undefined ? 2 : 0; }
    throw new UsageError(`unknown command "${command}"`);
  } catch (e) {
    return reportFailure(e, known ? `coif ${command} --help` : 'coif --help');
  }
}

/**
 * Prints any failure as one `coif: …` line with its cause, the last line on
 * stderr: before it, a usage mistake names `help` (the command that lists the
 * options) and COIF_DEBUG=1 prints the stack. Gives the exit code: 2 for a usage mistake, else 1.
 */
export function reportFailure(e: unknown, help = 'coif --help'): number {
  const message = e instanceof Error ? e.message || e.name : String(e);
  if (process.env.COIF_DEBUG === '1' && e instanceof Error && e.stack) process.stderr.write(`${e.stack}\n`);
  if (e instanceof UsageError) process.stderr.write(`(${help} lists the options)\n`);
  process.stderr.write(`coif: ${message.trim().replace(/\s*[\r\n]+\s*/g, ' ')}\n`);
  return e instanceof UsageError ? 2 : 1;
}
