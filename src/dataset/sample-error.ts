/** A reason a sample has no groom: a draw its hair cannot take (a cut above every root, say). The same draw fails the same way again. */
export class SampleError extends Error {
  override name = 'SampleError';
}
