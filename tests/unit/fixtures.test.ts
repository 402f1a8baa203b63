import { describe, expect, it } from 'vitest';
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';

// the shared originals exist in the team's checkout, not in a CI clone: compared only where they are
const root = resolve(import.meta.dirname, '../..');
const pairs = [
  ['tests/fixtures/math-api.md', '../shared/math-api.md'],
  ['tests/fixtures/rotations-lecture-fr.md', '../shared/lecture/rotations-lecture-fr.md'],
] as const;

describe('the test fixtures are the shared documents', () => {
  it.each(pairs)('%s is a copy of %s', (copy, original) => {
    const source = resolve(root, original);
    if (!existsSync(source)) return; // a clone on its own: the copy is what there is
    expect(readFileSync(resolve(root, copy), 'utf8')).toBe(readFileSync(source, 'utf8'));
  });
});
