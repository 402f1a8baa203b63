/** Every error of the math module is a RangeError whose message says what was wrong and what is expected. */
export function fail(message: string): never {
  throw new RangeError(message);
}

/**
 * `length` finite numbers, in an array or a typed array: [1, 2] for a Vec3 or "1,2,3" from untyped JavaScript is not
 * one.
 */
export function isFiniteTuple(values: readonly number[], length: number): boolean {
  if (!(Array.isArray(values) || ArrayBuffer.isView(values)) || values.length !== length) return false;
  for (const x of values) if (typeof x !== 'number' || !Number.isFinite(x)) return false;
  return true;
}

/** Formats a value for an error message: short, and never the whole of a huge input. */
export function show(values: readonly number[]): string {
  if (!Array.isArray(values) && !ArrayBuffer.isView(values))
    return `“${String(values).slice(0, 40)}” (not an array of numbers)`;
  if (values.length > 16) return `(${values.length} values)`;
  return `(${Array.from(values)
    .map((x) =>
      typeof x === 'number' && Number.isFinite(x)
        ? String(+x.toPrecision(6))
        : Array.isArray(x)
          ? `[${String(x).slice(0, 20)}]`
          : String(x),
    )
    .join(', ')})`;
}
