/** The `coif` command: dispatches to its subcommands. */
import { modelCommand, MODEL_USAGE } from './model-command.ts';
import { applyCommand, APPLY_USAGE } from './apply-command.ts';
import { renderCommand, RENDER_USAGE } from './render-command.ts';
import { bridgeCommand, BRIDGE_USAGE } from './bridge-command.ts';
import { exportCommand, EXPORT_USAGE } from './export-command.ts';
import { importCommand, IMPORT_USAGE } from './import-command.ts';
import { simulateCommand, SIMULATE_USAGE } from './simulate-command.ts';
import { datasetCommand, DATASET_USAGE } from './dataset-command.ts';
import { regrowOverThreads } from './regrowth-threads.ts';
import { UsageError } from './usage-error.ts';

const USAGE = `usage: coif <command> [options]
commands:
  model    grow the default hairstyle and print its statistics
  apply    replay a style document and print statistics of the result
  render   render the default hair or a style document to a PNG
  export   write a style's hair for Blender, Unreal, Houdini or research tools
  import   start a style from another tool's strands
  simulate bake a style's hair moving with a turning head into animated Alembic
  dataset  make many hairstyles drawn from a recipe (strands, renders, orientation maps), here or on a Ray cluster
  bridge   relay OpenTrack's poses to the app's tracker relay

${MODEL_USAGE}

${APPLY_USAGE}

${RENDER_USAGE}

${EXPORT_USAGE}

${IMPORT_USAGE}

${SIMULATE_USAGE}

${DATASET_USAGE}

${BRIDGE_USAGE}

Every failure prints one "coif: …" line and exits with 1 (2 for a mistake in the options);
COIF_DEBUG=1 also prints the stack.`;

export async function main(argv: string[]): Promise<number> {
  const print = (line: string) => process.stdout.write(line + '\n');
  const warn = (line: string) => process.stderr.write(line + '\n');
  const [command, ...rest] = argv;
  // These grow or style hair: its strands regrow over a thread per core.
  if (command === 'model' || command === 'apply' || command === 'export' || command === 'import' || command === 'render') regrowOverThreads();
  try {
    switch (command) {
      case 'model': await modelCommand(rest, print); return 0;
      case 'apply': await applyCommand(rest, print); return 0;
      case 'render': await renderCommand(rest, print, warn); return 0;
      case 'export': await exportCommand(rest, print, warn); return 0;
      case 'import': await importCommand(rest, print, warn); return 0;
      case 'simulate': await simulateCommand(rest, print); return 0;
      case 'dataset': return await datasetCommand(rest, print, (text) => process.stderr.write(text));
      case 'bridge': return await bridgeCommand(rest, print, warn);
      case undefined: case '--help': case '-h': case 'help': print(USAGE); return command === undefined ? 2 : 0;
      default: throw new UsageError(`unknown command "${command}"`);
    }
  } catch (e) {
    return reportFailure(e, COMMANDS.includes(command) ? `coif ${command} --help` : 'coif --help');
  }
}

const COMMANDS = ['model', 'apply', 'render', 'export', 'import', 'simulate', 'dataset', 'bridge'];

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
