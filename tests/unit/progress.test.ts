import { describe, expect, it } from 'vitest';
import { memoryStore, PROGRESS_KEY, progressStore, type Store } from '../../src/ui/progress';

function memory(initial?: string): Store & { data: Map<string, string> } {
  const data = new Map<string, string>(initial === undefined ? [] : [[PROGRESS_KEY, initial]]);
  return {
    data,
    getItem: (k) => data.get(k) ?? null,
    setItem: (k, v) => void data.set(k, v),
    removeItem: (k) => void data.delete(k),
  };
}

describe('exercise progress in localStorage', () => {
  it('records solved seeds once each, counts, keeps typed work by id and seed, resets', () => {
    const store = progressStore(memory());
    expect(store.solvedCount(['a', 'b'])).toBe(0);
    store.markSolved('a', 4);
    store.markSolved('a', 4);
    store.markSolved('a', 9);
    store.markSolved('b', 1);
    expect(store.solvedSeeds('a')).toEqual([4, 9]);
    expect(store.solvedCount(['a', 'b', 'c'])).toBe(2);
    expect(store.solvedCount(['a', 'b', 'a'], 4)).toBe(1);
    store.saveWork('a', 4, { lang: 'fr', fields: ['0,5 ; 1', ''] });
    expect(store.work('a', 4)).toEqual({ lang: 'fr', fields: ['0,5 ; 1', ''] });
    expect(store.work('a', 9)).toBeNull();
    store.reset();
    expect(store.read()).toEqual({ solved: {}, work: {} });
  });
  it('corrupt or foreign JSON is an empty record, and what has the right shape is kept', () => {
    for (const text of ['{not json', 'null', '42', '[1,2]', '{"solved":"x","work":7}']) {
      expect(progressStore(memory(text)).read(), text).toEqual({ solved: {}, work: {} });
    }
    const mixed = progressStore(
      memory(
        JSON.stringify({
          solved: { a: [1, 'x', -2, 1.5, 3], b: 'no', c: [] },
          work: { 'a@1': { lang: 'en', fields: ['1, 2'] }, 'b@1': { fields: [3] } },
        }),
      ),
    );
    expect(mixed.read()).toEqual({ solved: { a: [1, 3] }, work: { 'a@1': { lang: 'en', fields: ['1, 2'] } } });
    mixed.markSolved('b', 2); // writing over a corrupt record works
    expect(mixed.solvedSeeds('b')).toEqual([2]);
  });
  it('a storage that throws, or none at all, never makes it throw', () => {
    const throwing: Store = {
      getItem: () => {
        throw new Error('SecurityError');
      },
      setItem: () => {
        throw new Error('QuotaExceeded');
      },
      removeItem: () => {
        throw new Error('SecurityError');
      },
    };
    for (const store of [progressStore(throwing), progressStore(null)]) {
      expect(() => {
        store.markSolved('a', 1);
        store.saveWork('a', 1, { lang: 'en', fields: ['1'] });
        store.reset();
      }).not.toThrow();
      expect(store.solvedSeeds('a')).toEqual([]);
      expect(store.work('a', 1)).toBeNull();
    }
    expect(() => progressStore()).not.toThrow(); // no window in Node: no storage
  });
  it('a memory store (a package in its LMS) keeps the progress for the page’s life, in no other store', () => {
    const one = progressStore(memoryStore());
    one.markSolved('rodrigues', 3);
    one.recordScore('quat-product', 0.5);
    expect([one.solvedCount(['rodrigues'], 3), one.bestScore('quat-product')]).toEqual([1, 0.5]);
    const next = progressStore(memoryStore()); // the next learner's page
    expect([next.solvedCount(['rodrigues'], 3), next.bestScore('quat-product')]).toEqual([0, null]);
  });
  it('typed work is bounded: the oldest instances are dropped first', () => {
    const m = memory();
    const store = progressStore(m);
    for (let seed = 1; seed <= 205; seed++) store.saveWork('a', seed, { lang: 'en', fields: [String(seed)] });
    expect(Object.keys(store.read().work)).toHaveLength(200);
    expect(store.work('a', 1)).toBeNull();
    expect(store.work('a', 205)).toEqual({ lang: 'en', fields: ['205'] });
  });
});

describe('best scores (partial credit, issue 27)', () => {
  it('keeps the best score per exercise, 1 once solved; the mean counts the unchecked as 0; bad stored scores dropped', () => {
    const mem = memory(JSON.stringify({ solved: {}, work: {}, best: { a: 0.5, b: 2, c: 'x' } }));
    const store = progressStore(mem);
    expect(store.bestScore('a')).toBe(0.5);
    expect(store.bestScore('b')).toBeNull();
    store.recordScore('a', 0.25);
    expect(store.bestScore('a')).toBe(0.5);
    store.recordScore('a', 7 / 9);
    expect(store.bestScore('a')).toBeCloseTo(7 / 9, 12);
    store.recordScore('b', Number.NaN);
    expect(store.bestScore('b')).toBeNull();
    store.markSolved('b', 3);
    expect(store.bestScore('b')).toBe(1);
    expect(store.meanBestScore(['a', 'b', 'c', 'a'])).toBeCloseTo((7 / 9 + 1 + 0) / 3, 12);
    store.reset();
    expect(store.bestScore('a')).toBeNull();
  });
});
