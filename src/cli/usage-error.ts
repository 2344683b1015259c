/** A mistake in how the command was called: exit code 2, with a pointer to the command's --help. */
export class UsageError extends Error {
  override name = 'UsageError';
}
