/**
 * Derive once per change: a page's `derive` splits into parts, each a function of only the parameters
 * it reads, wrapped in `memoLast`; scrubbing one parameter (t) then recomputes only the parts that read it.
 */

/** Equal as values: numbers (NaN equals NaN), strings, booleans, null, and arrays and plain objects of them. */
export function sameValue(a: unknown, b: unknown): boolean {
  if (Object.is(a, b)) return true;
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return false;
  if (Array.isArray(a) !== Array.isArray(b)) return false;
  const keysA = Object.keys(a),
    keysB = Object.keys(b);
  return (
    keysA.length === keysB.length &&
    keysA.every((k) => sameValue((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k]))
  );
}

/** `fn` remembering its last call: the same result (the same object) while the arguments are the same values. */
export function memoLast<A extends readonly unknown[], R>(fn: (...args: A) => R): (...args: A) => R {
  let last: { args: A; result: R } | null = null;
  return (...args: A) => {
    if (last === null || !sameValue(last.args, args)) last = { args, result: fn(...args) };
    return last.result;
  };
}
