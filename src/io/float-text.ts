/** A number as USD and OBJ text take it: 9 significant digits, so any float32 comes back exactly. */
export const floatText = (v: number): string => Number(v.toPrecision(9)).toString();
