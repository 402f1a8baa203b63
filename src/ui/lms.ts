/**
 * A sheet inside an LMS (issue 27): the SCORM runtime on the content's side. `findLmsApi` looks for the
 * LMS's API object by the standard discovery (up the frames' parents, then the opener's), `lmsConnection`
 * speaks SCORM 1.2 or 2004 through one vocabulary, and `sheetSession` reports a sheet: the status, each
 * Check as an interaction, the score, the progress in `cmi.suspend_data`. No DOM here: the window and
 * the API are passed in (tests give fakes); without an API nothing of this runs and the page is as always.
 */

/** SCORM 1.2's API object (`window.API`): every call takes and returns strings. */
export interface Scorm12Api {
  LMSInitialize(arg: ''): string;
  LMSGetValue(key: string): string;
  LMSSetValue(key: string, value: string): string;
  LMSCommit(arg: ''): string;
  LMSFinish(arg: ''): string;
}

/** SCORM 2004's API object (`window.API_1484_11`). */
export interface Scorm2004Api {
  Initialize(arg: ''): string;
  GetValue(key: string): string;
  SetValue(key: string, value: string): string;
  Commit(arg: ''): string;
  Terminate(arg: ''): string;
}

export type FoundApi =
  { readonly version: '1.2'; readonly api: Scorm12Api } | { readonly version: '2004'; readonly api: Scorm2004Api };

/** What discovery reads of a window (a frame's window, its parent, its opener). */
export interface WindowLike {
  readonly parent?: WindowLike | null;
  readonly opener?: WindowLike | null;
  readonly API?: unknown;
  readonly API_1484_11?: unknown;
}

/** How far up the frames discovery climbs: the ADL's sample script stops at 7 (an LMS nests a few frames). */
export const MAX_FRAME_DEPTH = 7;

const has = (x: unknown, names: readonly string[]) =>
  typeof x === 'object' && x !== null && names.every((n) => typeof (x as Record<string, unknown>)[n] === 'function');

/** The API in this window, 2004 first (an LMS offering both prefers it); a cross-origin frame reads as none. */
function apiIn(win: WindowLike): FoundApi | null {
  try {
    if (has(win.API_1484_11, ['Initialize', 'SetValue', 'Commit', 'Terminate']))
      return { version: '2004', api: win.API_1484_11 as Scorm2004Api };
    if (has(win.API, ['LMSInitialize', 'LMSSetValue', 'LMSCommit', 'LMSFinish']))
      return { version: '1.2', api: win.API as Scorm12Api };
  } catch {
    // another origin's window: reading its properties throws
  }
  return null;
}

/** Up the parents from `win` (itself first), at most `MAX_FRAME_DEPTH` steps. */
function upFrames(win: WindowLike): FoundApi | null {
  let current: WindowLike | null | undefined = win;
  for (let depth = 0; current && depth <= MAX_FRAME_DEPTH; depth++) {
    const found = apiIn(current);
    if (found) return found;
    let parent: WindowLike | null | undefined;
    try {
      parent = current.parent;
    } catch {
      return null;
    }
    if (!parent || parent === current) return null; // the top window is its own parent
    current = parent;
  }
  return null;
}

/** The standard discovery: this window and its parents, then the opener (a package opened in a new window) and its. */
export function findLmsApi(win: WindowLike): FoundApi | null {
  const found = upFrames(win);
  if (found) return found;
  let top: WindowLike = win;
  try {
    for (let depth = 0; top.parent && top.parent !== top && depth < MAX_FRAME_DEPTH; depth++) top = top.parent;
    return top.opener ? upFrames(top.opener) : null;
  } catch {
    return null;
  }
}

/** An exercise's Check as the LMS hears it. */
export interface Attempt {
  /** The exercise's id (an interaction's id: no spaces). */
  readonly id: string;
  /** The student's answer as typed, its fields joined by ` | `. */
  readonly response: string;
  /** In [0, 1]: 1 right, 0 wrong, between: partial credit. */
  readonly score: number;
}

/** The LMS in SCORM 1.2's words (cmi.core.*), whatever its version; every call says whether the LMS took it. */
export interface LmsConnection {
  readonly version: '1.2' | '2004';
  initialize(): boolean;
  get(key: string): string;
  set(key: string, value: string): boolean;
  /**
   * The sheet's status: 1.2's one `lesson_status` (passed, failed, completed, incomplete); 2004's completion (completed
   * once `everyChecked`) and success (passed, failed, or unknown) apart.
   */
  setStatus(status: string, everyChecked: boolean): boolean;
  commit(): boolean;
  finish(): boolean;
}

const ok = (result: string) => result === 'true';

/** SCORM 2004's name of a 1.2 data element (interactions renamed their response; scores moved out of core). */
function key2004(key: string): string {
  return key
    .replace(/^cmi\.core\.score\./, 'cmi.score.')
    .replace(/^cmi\.core\.exit$/, 'cmi.exit')
    .replace(/^cmi\.core\.entry$/, 'cmi.entry')
    .replace(/^cmi\.core\.session_time$/, 'cmi.session_time')
    .replace(/\.student_response$/, '.learner_response');
}

/**
 * SCORM 2004's value of a 1.2 value (“wrong” became “incorrect”; 1.2's fill-in of free text is 2004's “other”; a
 * 1.2 timespan HHHH:MM:SS.SS is an ISO 8601 duration).
 */
function value2004(key: string, value: string): string {
  if (/\.result$/.test(key) && value === 'wrong') return 'incorrect';
  if (/\.type$/.test(key) && value === 'fill-in') return 'other';
  const span = /^(\d{2,4}):(\d{2}):(\d{2}(?:\.\d{1,2})?)$/.exec(value);
  if (key === 'cmi.core.session_time' && span) return `PT${Number(span[1])}H${Number(span[2])}M${Number(span[3])}S`;
  return value;
}

/** A duration as SCORM 1.2's CMITimespan, HHHH:MM:SS.SS (hours up to 9999). */
export function timespan12(durationMs: number): string {
  const centis = Math.min(Math.max(0, Math.round(durationMs / 10)), 9999 * 360_000 + 359_999);
  const two = (n: number) => String(n).padStart(2, '0');
  const hours = Math.floor(centis / 360_000);
  const minutes = Math.floor((centis % 360_000) / 6000);
  const seconds = Math.floor((centis % 6000) / 100);
  return `${two(hours)}:${two(minutes)}:${two(seconds)}.${two(centis % 100)}`;
}

export function lmsConnection(found: FoundApi): LmsConnection {
  if (found.version === '1.2') {
    const { api } = found;
    return {
      version: '1.2',
      initialize: () => ok(api.LMSInitialize('')),
      get: (key) => String(api.LMSGetValue(key) ?? ''),
      set: (key, value) => ok(api.LMSSetValue(key, value)),
      setStatus: (status) => ok(api.LMSSetValue('cmi.core.lesson_status', status)),
      commit: () => ok(api.LMSCommit('')),
      finish: () => ok(api.LMSFinish('')),
    };
  }
  const { api } = found;
  const set = (key: string, value: string) => ok(api.SetValue(key, value));
  return {
    version: '2004',
    initialize: () => ok(api.Initialize('')),
    get: (key) => String(api.GetValue(key === 'cmi.core.lesson_status' ? 'cmi.completion_status' : key2004(key)) ?? ''),
    set: (key, value) => set(key2004(key), value2004(key, value)),
    setStatus(status, everyChecked) {
      // 1.2's one status is 2004's two: completion (every exercise checked), and success by the pass mark
      const success = status === 'passed' || status === 'failed' ? status : 'unknown';
      return (
        set('cmi.completion_status', everyChecked ? 'completed' : 'incomplete') && set('cmi.success_status', success)
      );
    },
    commit: () => ok(api.Commit('')),
    finish: () => ok(api.Terminate('')),
  };
}

/** What the sheet keeps in `cmi.suspend_data`: each exercise's best score, and its last answer where room allows. */
export interface SheetProgress {
  /** Per exercise, in the sheet's order: its best score in [0, 1], or null (never checked). */
  readonly scores: readonly (number | null)[];
  /** Per exercise: its last answer as typed ('' when none, or when it did not fit). */
  readonly responses: readonly string[];
}

/** SCORM 1.2's cmi.suspend_data is a CMIString4096: the encoding stays within it, answers dropped last first. */
export const SUSPEND_LIMIT = 4096;

/** FNV-1a of the sheet, base 36: another sheet's suspend data (a package replaced in its activity) is not read. */
export function sheetKey(ids: readonly string[], seed: number): string {
  let h = 0x811c9dc5;
  const text = `${ids.join(',')}@${seed}`;
  for (let i = 0; i < text.length; i++) h = Math.imul(h ^ text.charCodeAt(i), 0x01000193);
  return (h >>> 0).toString(36);
}

/** JSON in ASCII only (\u escapes): its length is its size in bytes, whatever the LMS stores it in. */
const asciiJson = (x: unknown) =>
  JSON.stringify(x).replace(/[\u0080-\uffff]/g, (c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`);

/**
 * `{"k":key,"s":[percent or null…],"r":[answer…]}`: scores as percents to 2 decimals, the digits the
 * score shows, so a restored sheet reports the score it reported before (a sheet of 60 is ≈ 400 characters),
 * then the answers, the last ones emptied first until the whole fits `limit`.
 */
export function encodeSuspend(
  ids: readonly string[],
  seed: number,
  progress: SheetProgress,
  limit = SUSPEND_LIMIT,
): string {
  const s = progress.scores.map((x) => (x === null ? null : Math.round(x * 10_000) / 100));
  const r = progress.responses.map((x) => x.slice(0, 255));
  let text = asciiJson({ k: sheetKey(ids, seed), s, r });
  for (let i = r.length - 1; text.length > limit && i >= 0; i--) {
    r[i] = '';
    text = asciiJson({ k: sheetKey(ids, seed), s, r });
  }
  return text;
}

/** The progress kept for this sheet, or none (empty, foreign, another sheet's, or not ours). */
export function decodeSuspend(ids: readonly string[], seed: number, text: string): SheetProgress | null {
  try {
    const raw = JSON.parse(text) as { k?: unknown; s?: unknown; r?: unknown };
    if (raw.k !== sheetKey(ids, seed) || !Array.isArray(raw.s) || raw.s.length !== ids.length) return null;
    const scores = raw.s.map((x) => (typeof x === 'number' && x >= 0 && x <= 100 ? x / 100 : null));
    const r = Array.isArray(raw.r) ? raw.r : [];
    return { scores, responses: ids.map((_, i) => (typeof r[i] === 'string' ? (r[i] as string) : '')) };
  } catch {
    return null;
  }
}

export interface SheetConfig {
  readonly ids: readonly string[];
  readonly seed: number;
  /** The lecturer's pass mark, a percentage of the sheet's score; null: completed once every exercise was checked. */
  readonly passMarkPercent: number | null;
}

/** The sheet's score as 1.2 reads it, 0 to 100: the mean of the exercises' best scores (one never checked: 0). */
export function sheetPercent(scores: readonly (number | null)[]): number {
  const sum = scores.reduce<number>((a, x) => a + (x ?? 0), 0);
  return scores.length === 0 ? 0 : Math.round((10_000 * sum) / scores.length) / 100;
}

/** incomplete until the pass mark is reached or every exercise was checked; then passed/failed (completed: no mark). */
export function lessonStatus(scores: readonly (number | null)[], passMarkPercent: number | null): string {
  const percent = sheetPercent(scores);
  if (passMarkPercent !== null && percent >= passMarkPercent) return 'passed';
  if (scores.some((x) => x === null)) return 'incomplete';
  return passMarkPercent === null ? 'completed' : 'failed';
}

export interface SheetSession {
  /** What was kept from an earlier visit (the page restores its marks and fields from it). */
  readonly restored: SheetProgress | null;
  /** One Check of the exercise at `index`: its interaction, the score, the status, the progress, a commit. */
  report(index: number, attempt: Attempt): void;
  /** LMSFinish (on `pagehide`), once. */
  finish(): void;
}

const round4 = (x: number) => Math.round(x * 10_000) / 10_000;

const whole = (text: string) => (/^\d+$/.test(text) ? Number(text) : 0);

/**
 * Initializes the LMS for this sheet (null if it refuses: the page then goes on without it). `nowMs` times the
 * session (its time is sent at the finish).
 */
export function sheetSession(
  lms: LmsConnection,
  config: SheetConfig,
  nowMs: () => number = () => Date.now(),
): SheetSession | null {
  if (!lms.initialize()) return null;
  const startMs = nowMs();
  const { ids, seed, passMarkPercent } = config;
  const restored = decodeSuspend(ids, seed, lms.get('cmi.suspend_data'));
  const scores = restored ? [...restored.scores] : ids.map(() => null as number | null);
  const responses = restored ? [...restored.responses] : ids.map(() => '');
  // interactions are a journal (1.2 cannot read them back): each Check appends one after those already there
  let next = whole(lms.get('cmi.interactions._count'));
  const status = lms.get('cmi.core.lesson_status');
  if (status === '' || status === 'not attempted' || status === 'unknown') {
    lms.setStatus('incomplete', false);
    lms.commit();
  }
  let finished = false;
  return {
    restored,
    report(index, { id, response, score }) {
      if (finished || index < 0 || index >= ids.length) return;
      scores[index] = Math.max(scores[index] ?? 0, score);
      responses[index] = response;
      const n = next++;
      lms.set(`cmi.interactions.${n}.id`, id);
      lms.set(`cmi.interactions.${n}.type`, 'fill-in');
      lms.set(`cmi.interactions.${n}.student_response`, response.slice(0, 255));
      // partial credit as the standard allows it: a decimal result between wrong (0) and correct (1)
      lms.set(`cmi.interactions.${n}.result`, score >= 1 ? 'correct' : score <= 0 ? 'wrong' : String(round4(score)));
      const percent = sheetPercent(scores);
      lms.set('cmi.core.score.min', '0');
      lms.set('cmi.core.score.max', '100');
      lms.set('cmi.core.score.raw', String(percent));
      if (lms.version === '2004') lms.set('cmi.score.scaled', String(Math.round(percent * 100) / 10_000)); // 66.67 → 0.6667, no float tail
      lms.setStatus(
        lessonStatus(scores, passMarkPercent),
        scores.every((x) => x !== null),
      );
      lms.set('cmi.suspend_data', encodeSuspend(ids, seed, { scores, responses }));
      lms.commit();
    },
    finish() {
      if (finished) return;
      finished = true;
      // suspend: the LMS gives the progress back at the next visit of the same attempt, while any exercise can still
      // be bettered (passed or failed too: the best scores stay); a normal exit once every one is solved
      lms.set('cmi.core.exit', scores.every((x) => x !== null && x >= 1) ? '' : 'suspend');
      lms.set('cmi.core.session_time', timespan12(nowMs() - startMs));
      lms.commit();
      lms.finish();
    },
  };
}
