/** A mistake in how the command was called: printed with usage, exit code 2. */
export class UsageError extends Error {
  override name = 'UsageError';
}
