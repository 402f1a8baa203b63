/**
 * The exercises' progress, kept in the browser (localStorage): which exercise ids were solved and for
 * which seeds, and the work by id and seed (the fields' texts, with the language they were typed in,
 * the hints shown and whether the solution was open), and each exercise's best score (partial credit). A storage that
 * is missing, blocked (a sandboxed iframe, a private window) or holds something else is an empty record: nothing here
 * ever throws. Imports no engine: the gallery uses it.
 */
import { h, setText } from './dom';

export const PROGRESS_KEY = 'rotations:exercises-progress';

/** The fields' texts of one exercise instance, in the order of its fields, and how far the reader looked. */
export interface Work {
  readonly lang: string;
  readonly fields: readonly string[];
  /** How many hints were shown. */
  readonly hints?: number;
  /** Whether the solution was open. */
  readonly solution?: boolean;
}

/** A work record as stored: the texts cut short, the hints a small count, the solution a flag. */
function cleanWork(w: Record<string, unknown> & { lang: string; fields: string[] }): Work {
  const hints =
    typeof w.hints === 'number' && Number.isInteger(w.hints) && w.hints > 0 ? Math.min(w.hints, 20) : undefined;
  return {
    lang: w.lang,
    fields: w.fields.map((f) => f.slice(0, MAX_TEXT)),
    ...(hints ? { hints } : {}),
    ...(w.solution === true ? { solution: true } : {}),
  };
}

export interface Progress {
  /** id → the seeds it was solved for, in the order solved. */
  readonly solved: Readonly<Record<string, readonly number[]>>;
  /** `id@seed` → what was typed. */
  readonly work: Readonly<Record<string, Work>>;
  /** id → the best score in [0, 1] a Check gave it (partial credit, issue 27), any seed. */
  readonly best?: Readonly<Record<string, number>>;
}

/** What a store needs of localStorage (tests pass their own). */
export type Store = Pick<Storage, 'getItem' | 'setItem' | 'removeItem'>;

const EMPTY: Progress = { solved: {}, work: {} };
/** Typed work kept for at most this many instances: the oldest is dropped first. */
const MAX_WORK = 200;
const MAX_TEXT = 2000;

/**
 * A store for this page's life only: a SCORM package in its LMS keeps its learner's progress in the LMS, not in a
 * browser that the next learner of a lab machine opens too.
 */
export function memoryStore(): Store {
  const items = new Map<string, string>();
  return {
    getItem: (key) => items.get(key) ?? null,
    setItem: (key, value) => void items.set(key, value),
    removeItem: (key) => void items.delete(key),
  };
}

function defaultStore(): Store | null {
  try {
    return window.localStorage; // reading the property itself throws where storage is blocked
  } catch {
    return null;
  }
}

const isRecord = (x: unknown): x is Record<string, unknown> => typeof x === 'object' && x !== null && !Array.isArray(x);

/** Only what has the right shape is kept: a corrupt or foreign entry is dropped, the rest stays. */
function clean(raw: unknown): Progress {
  if (!isRecord(raw)) return EMPTY;
  const solved: Record<string, number[]> = {};
  if (isRecord(raw.solved)) {
    for (const [id, seeds] of Object.entries(raw.solved)) {
      if (!Array.isArray(seeds)) continue;
      const good = seeds.filter((s): s is number => Number.isInteger(s) && s >= 1);
      if (good.length > 0) solved[id] = [...new Set(good)];
    }
  }
  const work: Record<string, Work> = {};
  if (isRecord(raw.work)) {
    for (const [key, w] of Object.entries(raw.work)) {
      if (
        isRecord(w) &&
        typeof w.lang === 'string' &&
        Array.isArray(w.fields) &&
        w.fields.every((f) => typeof f === 'string')
      ) {
        work[key] = cleanWork(w as typeof w & { lang: string; fields: string[] });
      }
    }
  }
  const best: Record<string, number> = {};
  if (isRecord(raw.best))
    for (const [id, score] of Object.entries(raw.best))
      if (typeof score === 'number' && score >= 0 && score <= 1) best[id] = score;
  return { solved, work, ...(Object.keys(best).length > 0 && { best }) };
}

export interface ProgressStore {
  read(): Progress;
  markSolved(id: string, seed: number): void;
  /** The seeds `id` was solved for (none: []). */
  solvedSeeds(id: string): readonly number[];
  /** How many of `ids` were solved for at least one seed (or for `seed`, when given). */
  solvedCount(ids: readonly string[], seed?: number): number;
  saveWork(id: string, seed: number, work: Work): void;
  work(id: string, seed: number): Work | null;
  reset(): void;
  /** Keeps `score` (in [0, 1]) as `id`'s best if it beats the one kept. */
  recordScore(id: string, score: number): void;
  /** `id`'s best score: 1 once solved, else the best a Check gave, else null (never checked). */
  bestScore(id: string): number | null;
  /** The mean of `ids`' best scores, 0 for those never checked (what the progress lines show). */
  meanBestScore(ids: readonly string[]): number;
}

export function progressStore(store: Store | null = defaultStore()): ProgressStore {
  const read = (): Progress => {
    try {
      const text = store?.getItem(PROGRESS_KEY);
      return text ? clean(JSON.parse(text)) : EMPTY;
    } catch {
      return EMPTY;
    }
  };
  const write = (p: Progress) => {
    try {
      store?.setItem(PROGRESS_KEY, JSON.stringify(p));
    } catch {
      // full or blocked: the page works on, it only forgets
    }
  };
  const solvedSeeds = (id: string) => read().solved[id] ?? [];
  return {
    read,
    solvedSeeds,
    markSolved(id, seed) {
      const p = read();
      const seeds = p.solved[id] ?? [];
      if (!seeds.includes(seed)) write({ ...p, solved: { ...p.solved, [id]: [...seeds, seed] } });
    },
    solvedCount(ids, seed) {
      const { solved } = read();
      return [...new Set(ids)].filter((id) =>
        seed === undefined ? (solved[id]?.length ?? 0) > 0 : solved[id]?.includes(seed) === true,
      ).length;
    },
    saveWork(id, seed, work) {
      const p = read();
      const key = `${id}@${seed}`;
      const rest = Object.entries(p.work)
        .filter(([k]) => k !== key)
        .slice(-(MAX_WORK - 1));
      write({ ...p, work: Object.fromEntries([...rest, [key, cleanWork({ ...work, fields: [...work.fields] })]]) });
    },
    work: (id, seed) => read().work[`${id}@${seed}`] ?? null,
    ...scoreMethods(read, write),
    reset() {
      try {
        store?.removeItem(PROGRESS_KEY);
      } catch {
        // blocked: nothing was kept either
      }
    },
  };
}

/** How long "Really reset?" waits for the second press. */
const CONFIRM_MS = 4000;

/**
 * A Reset button that asks first, by keyboard too: the first press turns it into "Really reset?"
 * for a few seconds, a second press resets. (No window.confirm: it blocks, and embeds may forbid it.)
 */
export function resetButton(
  labels: { readonly reset: string; readonly confirm: string; readonly done: string },
  onReset: () => void,
): HTMLElement {
  const button = h('button', { type: 'button', class: 'quiet reset-progress', text: labels.reset });
  const status = h('span', { class: 'copy-status', role: 'status' });
  let timer: number | undefined;
  const calm = () => {
    timer = undefined;
    button.classList.remove('confirming');
    setText(button, labels.reset);
  };
  button.addEventListener('click', () => {
    if (timer === undefined) {
      button.classList.add('confirming');
      setText(button, labels.confirm);
      setText(status, '');
      timer = window.setTimeout(calm, CONFIRM_MS);
      return;
    }
    window.clearTimeout(timer);
    calm();
    onReset();
    setText(status, labels.done);
  });
  return h('span', { class: 'copy' }, button, status);
}

/** The best scores (partial credit, issue 27): a solved exercise counts 1 whatever was kept. */
function scoreMethods(
  read: () => Progress,
  write: (p: Progress) => void,
): Pick<ProgressStore, 'recordScore' | 'bestScore' | 'meanBestScore'> {
  const bestOf = (p: Progress, id: string): number | null =>
    (p.solved[id]?.length ?? 0) > 0 ? 1 : (p.best?.[id] ?? null);
  return {
    recordScore(id, score) {
      const p = read();
      if (!(score >= 0 && score <= 1) || (p.best?.[id] ?? -1) >= score) return;
      write({ ...p, best: { ...p.best, [id]: score } });
    },
    bestScore: (id) => bestOf(read(), id),
    meanBestScore(ids) {
      const p = read();
      const unique = [...new Set(ids)];
      return unique.length === 0 ? 0 : unique.reduce((s, id) => s + (bestOf(p, id) ?? 0), 0) / unique.length;
    },
  };
}

/** A score in [0, 1] as a whole percentage, in the language's way ("78%", « 78 % »). */
export function percentText(score: number, lang: string): string {
  const n = Math.round(score * 100);
  return lang === 'fr' ? `${n}\u202f%` : `${n}%`;
}
