import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { BUDGETS, budgetsTable, checkBudgets, marked } from '../../bench/budgets';

describe('the bench budgets', () => {
  it('are the issue’s, one per figure', () => {
    expect(BUDGETS.map((b) => [b.id, b.limit, b.unit])).toEqual([
      ['bytes', 250, 'KB'],
      ['busy', 1.5, '× bare'],
      ['input', 16, 'ms'],
      ['drag', 1.15, '× bare'],
      ['picture4', 50, 'ms'],
    ]);
  });

  it('are listed in README’s bench section exactly as the script defines them', () => {
    const readme = readFileSync(new URL('../../README.md', import.meta.url), 'utf8');
    const header = budgetsTable().split('\n')[0]!;
    const start = readme.indexOf(header);
    expect(start, 'README holds the budgets table').toBeGreaterThanOrEqual(0);
    expect(readme.slice(start).split('\n\n')[0]).toBe(budgetsTable());
  });
});

describe('checkBudgets', () => {
  const run = {
    bare: { busyMs: 50, orbitP95Ms: 20 },
    pages: [
      { name: 'euler/', initialBytes: 250 * 1024, busyMs: 75 },
      { name: 'axis-angle/', initialBytes: 250 * 1024 + 1, busyMs: 75.5 },
    ],
    inputs: [
      { name: 'euler', kind: 'slider' as const, p95Ms: 16, p95MsAtX4: 50 },
      { name: 'axis-angle', kind: 'slider' as const, p95Ms: 16.1, p95MsAtX4: 50.1 },
      { name: 'camera orbit', kind: 'drag' as const, p95Ms: 23, p95MsAtX4: 40 },
      { name: 'arcball object', kind: 'drag' as const, p95Ms: 23.2 },
      { name: 'typing', kind: 'type' as const, p95Ms: 3, p95MsAtX4: 12 },
    ],
  };
  const verdicts = checkBudgets(run);
  const ok = (budget: string, subject: string) =>
    verdicts.find((v) => v.budget === budget && v.subject === subject)?.ok;

  it('passes a figure at its budget and fails one just over', () => {
    expect(ok('bytes', 'euler/')).toBe(true);
    expect(ok('bytes', 'axis-angle/')).toBe(false);
    expect(ok('busy', 'euler/')).toBe(true); // 75 / 50 = 1.5
    expect(ok('busy', 'axis-angle/')).toBe(false);
    expect(ok('input', 'euler')).toBe(true);
    expect(ok('input', 'axis-angle')).toBe(false);
    expect(ok('picture4', 'euler')).toBe(true);
    expect(ok('picture4', 'axis-angle')).toBe(false);
  });

  it('judges drags against the bare page’s orbit, typed keys at ×4 only', () => {
    expect(verdicts.find((v) => v.budget === 'drag' && v.subject === 'camera orbit')?.value).toBeCloseTo(1.15);
    expect(ok('drag', 'camera orbit')).toBe(true);
    expect(ok('drag', 'arcball object')).toBe(false);
    expect(ok('input', 'typing')).toBeUndefined();
    expect(ok('picture4', 'typing')).toBe(true);
    expect(ok('input', 'camera orbit')).toBeUndefined();
  });

  it('leaves out a figure not measured, and ratios without the bare figure', () => {
    expect(ok('picture4', 'arcball object')).toBeUndefined();
    const noBare = checkBudgets({ ...run, bare: {} });
    expect(noBare.some((v) => v.budget === 'busy' || v.budget === 'drag')).toBe(false);
    expect(noBare.filter((v) => v.budget === 'bytes')).toHaveLength(2);
  });

  it('marks a figure with its verdict', () => {
    expect(marked({ budget: 'bytes', subject: 'x', value: 288.04, ok: false })).toBe('288.0 ✗');
    expect(marked({ budget: 'busy', subject: 'x', value: 1.234, ok: true }, 2)).toBe('1.23 ✓');
    expect(marked(undefined)).toBe('—');
  });
});
