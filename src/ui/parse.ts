/**
 * Numbers as people type them: `1, 2, 3`, `[1 2 3]`, `(1;2;3)`, decimal commas (`1,5; 2`, `1,5 2,5 3`),
 * a real minus sign `−`. Pure; errors are message keys with their values, shown next to the field.
 */
import type { MessageKey } from '../i18n';

export type ParseResult =
  | { readonly ok: true; readonly values: number[] }
  | { readonly ok: false; readonly key: MessageKey; readonly vars: Record<string, string | number> };

const NUMBER = /^[+-]?(\d+(\.\d*)?|\.\d+)(e[+-]?\d+)?$/i;

export function parseNumber(token: string): number | null {
  const t = token.trim().replace(/[−–]/g, '-').replace(',', '.');
  if (!NUMBER.test(t)) return null;
  const x = Number(t);
  return Number.isFinite(x) ? x : null;
}

/**
 * Semicolons separate when present; else commas, when they give `count` parts without spaces
 * inside any; else whitespace (and commas are decimal commas).
 */
function tokens(text: string, count: number): string[] {
  const inner = text.trim().replace(/^[[({]\s*/, '').replace(/\s*[\])}]$/, '').trim();
  if (inner === '') return [];
  if (inner.includes(';')) return inner.split(';');
  const byComma = inner.split(',');
  const commasSeparate = byComma.length === count && byComma.every((part) => !/\S\s+\S/.test(part.trim()));
  return commasSeparate ? byComma : inner.split(/\s+/);
}

/** Exactly `count` finite numbers, or the reason why not. */
export function parseNumbers(text: string, count: number): ParseResult {
  const parts = tokens(text.slice(0, 500), count).map((x) => x.trim()).filter((x) => x !== '');
  const values: number[] = [];
  for (const part of parts) {
    const x = parseNumber(part);
    if (x === null) return { ok: false, key: 'input.invalidNumber', vars: { text: part.slice(0, 30) } };
    values.push(x);
  }
  if (values.length !== count) return { ok: false, key: 'input.wrongCount', vars: { expected: count, count: values.length } };
  return { ok: true, values };
}

/**
 * One row of a size×size matrix, or the whole matrix row by row (size² numbers, nested brackets
 * allowed, as pasted from `[[1,0,0],[0,1,0],[0,0,1]]` or the arguments of `Matrix4.set(…)`).
 */
export function parseMatrixRow(text: string, size: number): ParseResult {
  const whole = parseNumbers(text.replace(/[[\]()]/g, ' '), size * size);
  return whole.ok ? whole : parseNumbers(text, size);
}
