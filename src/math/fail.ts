/** Every error of the math module is a RangeError whose message says what was wrong and what is expected. */
export function fail(message: string): never {
  throw new RangeError(message);
}

export function isFiniteTuple(values: readonly number[]): boolean {
  for (const x of values) if (!Number.isFinite(x)) return false;
  return true;
}

/** Formats a value for an error message: short, and never the whole of a huge input. */
export function show(values: readonly number[]): string {
  return `(${values.map((x) => (Number.isFinite(x) ? String(+x.toPrecision(6)) : String(x))).join(', ')})`;
}
