/**
 * A sentence a page shows only when its numbers decide it. Each page lists the predicates behind its
 * conditional sentences (equal, unique, impossible, halves, exactly 90°…) in one table, `CLAIMS` in its
 * state.ts, so that a reviewer audits them in one place; tests/unit/claims-<page>.test.ts drives the
 * page's derive through each predicate's boundary states and checks the sentence shown against an
 * independent computation (three.js, gl-matrix or a few lines of the test's own).
 */
import type { MessageKey } from '../i18n';

export interface Claim {
  /** The predicate's name: a field of the page's derived value, or a function of its state.ts. */
  readonly predicate: string;
  /** The sentences (message keys) it chooses between. */
  readonly messages: readonly MessageKey[];
  /** Its tolerance, with the number and what it is measured on ("‖Rt − t‖ ≤ 10⁻⁶ ‖t‖"). */
  readonly tolerance: string;
}

/** A page's table of claims: typed once, readonly. */
export const claims = (table: readonly Claim[]): readonly Claim[] => table;
