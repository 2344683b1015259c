/**
 * Per-strand flags, one byte a strand: what the editor sets for the view to
 * draw (the hair shader reads the same bits) and the picker to skip.
 */
export const STRAND_SELECTED = 1;
export const STRAND_LOCKED = 2;
/** Another region is isolated: neither drawn nor picked. */
export const STRAND_HIDDEN = 4;
