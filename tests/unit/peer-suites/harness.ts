/**
 * The peers' rotation tests, ported as data: each case keeps its source (repository, file, commit,
 * test name), its input, its expected value and its tolerance; the adapters translate the peer's
 * layout (column-major arrays, scalar-first quaternions, per-axis Euler angles, degrees) into ours.
 * A case passes, or is not applicable (a peer-only feature, said in one line), or is a documented
 * convention difference (checked against our documented behaviour).
 */
import { expect, it } from 'vitest';

export interface Source {
  repo: string;
  file: string;
  commit: string;
  test: string;
}

export type Status =
  { kind: 'pass' } | { kind: 'not-applicable'; reason: string } | { kind: 'convention'; difference: string };

export interface Case<Input, Expected> {
  name: string;
  source: Source;
  input: Input;
  expected: Expected;
  /** The largest difference accepted, in the units of the comparison (0: exact). */
  tolerance: number;
  status?: Status;
}

export const notApplicable = (reason: string): Status => ({ kind: 'not-applicable', reason });
export const convention = (difference: string): Status => ({ kind: 'convention', difference });

/**
 * One `it` per case: `measure(input, expected)` returns the difference between what our math gives
 * and the peer's expected value (0 when a boolean property holds, Infinity when it does not).
 */
export function runCases<I, E>(cases: readonly Case<I, E>[], measure: (input: I, expected: E) => number): void {
  // a peer-only feature is not a skipped test: the cases are listed, each with its one-line reason
  const notApplicableCases = cases.filter((c) => c.status?.kind === 'not-applicable');
  if (notApplicableCases.length > 0) {
    it(`${notApplicableCases.length} case(s) not applicable, each with its reason`, () => {
      for (const c of notApplicableCases)
        expect(c.status?.kind === 'not-applicable' && c.status.reason.trim().length > 0, c.name).toBe(true);
    });
  }
  for (const c of cases) {
    const status = c.status ?? { kind: 'pass' };
    if (status.kind === 'not-applicable') continue;
    const title = `${c.name} [${c.source.test}]`;
    const check = () => expect(measure(c.input, c.expected)).toBeLessThanOrEqual(c.tolerance);
    if (status.kind === 'convention') it(`${title} — convention difference: ${status.difference}`, check);
    else it(title, check);
  }
}

/** 0 when the property holds, Infinity when not: for the peers' `assert.ok(a < b)` style checks. */
export const holds = (ok: boolean): number => (ok ? 0 : Infinity);
