import { describe, expect, it } from 'vitest';
import {
  decodeSuspend,
  encodeSuspend,
  findLmsApi,
  lessonStatus,
  lmsConnection,
  MAX_FRAME_DEPTH,
  sheetPercent,
  timespan12,
  sheetSession,
  SUSPEND_LIMIT,
  type Scorm12Api,
  type Scorm2004Api,
  type WindowLike,
} from '../../src/ui/lms';
import { EXERCISES } from '../../src/exercises';
import { Scorm12API, Scorm2004API } from 'scorm-again';

/** A SCORM 1.2 LMS that records every call, in order, and keeps what was set. */
function fake12(initial: Record<string, string> = {}) {
  const calls: string[] = [];
  const data = new Map(Object.entries(initial));
  const api: Scorm12Api = {
    LMSInitialize: () => (calls.push('LMSInitialize'), 'true'),
    LMSGetValue: (k) => (calls.push(`get ${k}`), data.get(k) ?? ''),
    LMSSetValue: (k, v) => (calls.push(`set ${k}=${v}`), data.set(k, v), 'true'),
    LMSCommit: () => (calls.push('LMSCommit'), 'true'),
    LMSFinish: () => (calls.push('LMSFinish'), 'true'),
  };
  return { api, calls, data };
}

function fake2004() {
  const calls: string[] = [];
  const api: Scorm2004Api = {
    Initialize: () => (calls.push('Initialize'), 'true'),
    GetValue: (k) => (calls.push(`get ${k}`), ''),
    SetValue: (k, v) => (calls.push(`set ${k}=${v}`), 'true'),
    Commit: () => (calls.push('Commit'), 'true'),
    Terminate: () => (calls.push('Terminate'), 'true'),
  };
  return { api, calls };
}

/** A chain of frames: `depth` windows, each the parent of the one before; the top is its own parent. */
function frames(depth: number, top: Partial<WindowLike> = {}): WindowLike[] {
  const topWin: { -readonly [K in keyof WindowLike]: WindowLike[K] } = { ...top };
  topWin.parent = topWin;
  const chain: WindowLike[] = [topWin as WindowLike];
  for (let i = 1; i < depth; i++) chain.unshift({ parent: chain[0] });
  return chain; // chain[0]: the innermost frame (the package's page)
}

describe('API discovery', () => {
  it('finds SCORM 1.2 and 2004 APIs in parents, prefers 2004 in one window, stops at the depth limit', () => {
    const { api } = fake12();
    expect(findLmsApi(frames(1, { API: api })[0]!)).toEqual({ version: '1.2', api });
    expect(findLmsApi(frames(3, { API: api })[0]!)).toEqual({ version: '1.2', api });
    const both = fake2004().api;
    expect(findLmsApi(frames(4, { API: api, API_1484_11: both })[0]!)?.version).toBe('2004');
    // the top is MAX_FRAME_DEPTH steps up: found; one more: not
    expect(findLmsApi(frames(MAX_FRAME_DEPTH + 1, { API: api })[0]!)?.api).toBe(api);
    expect(findLmsApi(frames(MAX_FRAME_DEPTH + 2, { API: api })[0]!)).toBeNull();
  });

  it('then looks in the opener (and its parents), and ignores an API that is not one', () => {
    const { api } = fake12();
    const lmsFrames = frames(2, { API: api });
    const popup = frames(2, { opener: lmsFrames[0] })[0]!;
    expect(findLmsApi(popup)).toEqual({ version: '1.2', api });
    expect(findLmsApi(frames(2, { API: { LMSInitialize: 'yes' } })[0]!)).toBeNull();
    expect(findLmsApi({})).toBeNull(); // no parent, no opener: a page opened on its own
  });

  it('a window whose properties throw (another origin) reads as none', () => {
    const hostile = {} as WindowLike;
    Object.defineProperty(hostile, 'API', {
      get: () => {
        throw new Error('cross-origin');
      },
    });
    Object.defineProperty(hostile, 'parent', {
      get: () => {
        throw new Error('cross-origin');
      },
    });
    expect(findLmsApi({ parent: hostile })).toBeNull();
  });
});

const ids = ['quat-product', 'rodrigues', 'normal-matrix'];

describe('a sheet session over SCORM 1.2', () => {
  it('initializes, marks incomplete, journals each Check as an interaction, scores, keeps progress, commits, finishes', () => {
    const { api, calls, data } = fake12({ 'cmi.core.lesson_status': 'not attempted' });
    const clock = [1_000, 1_000 + 3_723_450]; // started, then finished 1 h 2 min 3.45 s later
    const session = sheetSession(lmsConnection({ version: '1.2', api }), { ids, seed: 7, passMarkPercent: 60 }, () =>
      clock.shift()!,
    )!;
    expect(session.restored).toBeNull();
    expect(calls).toEqual([
      'LMSInitialize',
      'get cmi.suspend_data',
      'get cmi.interactions._count',
      'get cmi.core.lesson_status',
      'set cmi.core.lesson_status=incomplete',
      'LMSCommit',
    ]);
    calls.length = 0;
    session.report(1, { id: 'rodrigues', response: '1, 2, 3', score: 0 });
    const suspend1 = encodeSuspend(ids, 7, { scores: [null, 0, null], responses: ['', '1, 2, 3', ''] });
    expect(calls).toEqual([
      'set cmi.interactions.0.id=rodrigues',
      'set cmi.interactions.0.type=fill-in',
      'set cmi.interactions.0.student_response=1, 2, 3',
      'set cmi.interactions.0.result=wrong',
      'set cmi.core.score.min=0',
      'set cmi.core.score.max=100',
      'set cmi.core.score.raw=0',
      'set cmi.core.lesson_status=incomplete',
      `set cmi.suspend_data=${suspend1}`,
      'LMSCommit',
    ]);
    session.report(0, { id: 'quat-product', response: '0, 0, 0, 1', score: 1 });
    session.report(2, { id: 'normal-matrix', response: '1 0 0; 0 1 0; 0 0 1', score: 1 });
    expect(data.get('cmi.interactions.2.id')).toBe('normal-matrix');
    expect(data.get('cmi.core.score.raw')).toBe('66.67');
    expect(data.get('cmi.core.lesson_status')).toBe('passed');
    calls.length = 0;
    session.finish();
    session.finish();
    // passed, but the second exercise can still be bettered: suspended, so that its progress comes back
    expect(calls).toEqual([
      'set cmi.core.exit=suspend',
      'set cmi.core.session_time=01:02:03.45',
      'LMSCommit',
      'LMSFinish',
    ]);
    session.report(0, { id: 'quat-product', response: 'x', score: 0 });
    expect(calls).toHaveLength(4); // after LMSFinish nothing more is sent
  });

  it('a reload restores the progress from suspend_data and appends after the interactions already there', () => {
    const first = fake12();
    const s1 = sheetSession(lmsConnection({ version: '1.2', api: first.api }), {
      ids,
      seed: 7,
      passMarkPercent: null,
    })!;
    s1.report(0, { id: 'quat-product', response: '0, 0, 0, 1', score: 1 });
    s1.finish();
    expect(first.data.get('cmi.core.exit')).toBe('suspend');
    const again = fake12({
      'cmi.suspend_data': first.data.get('cmi.suspend_data')!,
      'cmi.interactions._count': '1',
      'cmi.core.lesson_status': 'incomplete',
    });
    const s2 = sheetSession(lmsConnection({ version: '1.2', api: again.api }), {
      ids,
      seed: 7,
      passMarkPercent: null,
    })!;
    expect(s2.restored).toEqual({ scores: [1, null, null], responses: ['0, 0, 0, 1', '', ''] });
    expect(again.calls).not.toContain('set cmi.core.lesson_status=incomplete'); // already so
    s2.report(1, { id: 'rodrigues', response: '1, 0, 0', score: 0 });
    expect(again.data.get('cmi.interactions.1.id')).toBe('rodrigues');
    expect(again.data.get('cmi.core.score.raw')).toBe('33.33'); // the first exercise's 1 kept
    // another sheet's (or another seed's) data is not read
    const other = fake12({ 'cmi.suspend_data': first.data.get('cmi.suspend_data')! });
    expect(
      sheetSession(lmsConnection({ version: '1.2', api: other.api }), { ids, seed: 8, passMarkPercent: null })!
        .restored,
    ).toBeNull();
  });

  it('an LMS that refuses to initialize gives no session (the page goes on as without one)', () => {
    const { api } = fake12();
    api.LMSInitialize = () => 'false';
    expect(sheetSession(lmsConnection({ version: '1.2', api }), { ids, seed: 1, passMarkPercent: null })).toBeNull();
  });
});

describe('the same session over SCORM 2004', () => {
  it('speaks 2004’s names: completion and success, learner_response, incorrect, other, scaled score, Terminate', () => {
    const { api, calls } = fake2004();
    const session = sheetSession(lmsConnection({ version: '2004', api }), { ids, seed: 7, passMarkPercent: 50 })!;
    session.report(0, { id: 'quat-product', response: '0, 0, 0, 1', score: 1 });
    session.report(1, { id: 'rodrigues', response: '1', score: 0 });
    session.finish();
    expect(calls).toContain('get cmi.completion_status');
    expect(calls.filter((c) => c.startsWith('set cmi.completion_status='))).toEqual(
      Array(3).fill('set cmi.completion_status=incomplete'), // one exercise never checked: not completed
    );
    expect(calls).toContain('set cmi.completion_status=incomplete');
    expect(calls).toContain('set cmi.interactions.0.type=other');
    expect(calls).toContain('set cmi.interactions.0.learner_response=0, 0, 0, 1');
    expect(calls).toContain('set cmi.interactions.1.result=incorrect');
    expect(calls).toContain('set cmi.score.raw=33.33');
    expect(calls).toContain('set cmi.score.scaled=0.3333');
    expect(calls).toContain('set cmi.success_status=unknown'); // 33 % < 50 %, one exercise left
    expect(calls.slice(-2)).toEqual(['Commit', 'Terminate']);
    expect(calls).toContain('set cmi.exit=suspend');
    expect(calls.find((c) => c.startsWith('set cmi.session_time='))).toMatch(
      /^set cmi\.session_time=PT0H0M\d+(\.\d+)?S$/,
    );
  });
});

describe('the finish', () => {
  it('suspends while an exercise can still be bettered (passed or failed too), a normal exit once all are solved', () => {
    const exitAfter = (scores: number[], passMarkPercent: number | null) => {
      const { api, data } = fake12();
      const s = sheetSession(lmsConnection({ version: '1.2', api }), { ids, seed: 7, passMarkPercent })!;
      scores.forEach((score, i) => s.report(i, { id: ids[i]!, response: 'x', score }));
      s.finish();
      return [data.get('cmi.core.lesson_status'), data.get('cmi.core.exit')];
    };
    expect(exitAfter([1, 0, 0], 50)).toEqual(['failed', 'suspend']);
    expect(exitAfter([1], 50)).toEqual(['incomplete', 'suspend']);
    expect(exitAfter([1, 1, 0], 50)).toEqual(['passed', 'suspend']);
    expect(exitAfter([1, 0, 0], null)).toEqual(['completed', 'suspend']);
    expect(exitAfter([1, 1, 1], 50)).toEqual(['passed', '']);
    expect(exitAfter([1, 1, 1], null)).toEqual(['completed', '']);
  });
  it('times the session as SCORM 1.2 writes a timespan: HHHH:MM:SS.SS', () => {
    expect([0, 3_723_450, 59_994, 36_000_000_000].map(timespan12)).toEqual([
      '00:00:00.00',
      '01:02:03.45',
      '00:00:59.99',
      '9999:59:59.99',
    ]);
  });
});

describe('status and score', () => {
  it('passed at the mark, failed below it once all were checked, incomplete before, completed without a mark', () => {
    expect(sheetPercent([1, 0.5, null])).toBe(50);
    expect(lessonStatus([1, 0.5, null], 50)).toBe('passed');
    expect(lessonStatus([1, 0.4, null], 50)).toBe('incomplete');
    expect(lessonStatus([1, 0.4, 0], 50)).toBe('failed');
    expect(lessonStatus([1, 0.4, 0], null)).toBe('completed');
    expect(lessonStatus([1, null], null)).toBe('incomplete');
    expect(lessonStatus([], 0)).toBe('passed');
  });
});

describe('suspend_data within SCORM 1.2’s 4096 characters', () => {
  const largest = EXERCISES.map((e) => e.id).slice(0, 60); // MAX_SHEET is 60; there are fewer exercises
  it('round-trips, the scores of the largest sheet always fit, long answers are dropped last first', () => {
    const scores = largest.map((_, i) => (i % 3 === 0 ? null : i % 3 === 1 ? 1 : 0.37));
    const short = largest.map((_, i) => `${i}, 0.5`);
    const text = encodeSuspend(largest, 999_999, { scores, responses: short });
    expect(decodeSuspend(largest, 999_999, text)).toEqual({ scores, responses: short });
    // the worst case: every answer a pasted 4×4 matrix of long numbers, in French, with ° signs
    const long = largest.map(() => 'é°'.repeat(40) + '-0,123456789 ; '.repeat(16));
    const full = encodeSuspend(largest, 999_999, { scores, responses: long });
    expect(full.length).toBeLessThanOrEqual(SUSPEND_LIMIT);
    expect(/^[\x20-\x7e]*$/.test(full)).toBe(true); // ASCII: its length is its size in bytes
    const back = decodeSuspend(largest, 999_999, full)!;
    expect(back.scores).toEqual(scores);
    expect(back.responses[0]).toBe(long[0]!.slice(0, 255));
    expect(back.responses.at(-1)).toBe('');
    const noAnswers = encodeSuspend(largest, 999_999, { scores, responses: largest.map(() => '') });
    expect(noAnswers.length).toBeLessThan(600);
    // 60 exercises (MAX_SHEET), even if there were that many
    const sixty = Array.from({ length: 60 }, (_, i) => `exercise-${i}`);
    expect(
      encodeSuspend(sixty, 1, { scores: sixty.map(() => 7 / 9), responses: sixty.map(() => 'x'.repeat(255)) }).length,
    ).toBeLessThanOrEqual(SUSPEND_LIMIT);
  });

  it('a partial score comes back to the 2 decimals of the percent the LMS was sent (7/9 → 77.78 %)', () => {
    const text = encodeSuspend(ids, 1, { scores: [7 / 9, 1, null], responses: ['', '', ''] });
    const back = decodeSuspend(ids, 1, text)!;
    expect(back.scores).toEqual([0.7778, 1, null]);
    expect(sheetPercent(back.scores)).toBe(sheetPercent([7 / 9, 1, null])); // 59.26 either way
  });

  it('foreign or broken suspend data is none', () => {
    expect(decodeSuspend(ids, 1, '')).toBeNull();
    expect(decodeSuspend(ids, 1, 'not json')).toBeNull();
    expect(decodeSuspend(ids, 1, '{"k":"x","s":[1,2,3]}')).toBeNull();
    const text = encodeSuspend(ids, 1, { scores: [1, null, 0], responses: ['a', 'b', 'c'] });
    expect(decodeSuspend(ids.slice(0, 2), 1, text)).toBeNull();
  });
});

describe('against a real LMS runtime: scorm-again', () => {
  /** Every SetValue the session makes is accepted (the runtime checks names, vocabularies and formats). */
  const refused: string[] = [];
  type Stored = { interactions: Record<string, Record<string, string>> };
  const stored = (api: { renderCMIToJSONObject(): unknown }) => (api.renderCMIToJSONObject() as { cmi: Stored }).cmi;
  /** The runtime's setter, each refusal noted with the runtime's error code. */
  const noting = (set: (k: string, v: string) => string, lastError: () => string) => (k: string, v: string) => {
    const result = set(k, v);
    if (result !== 'true') refused.push(`${k}=${v}: ${lastError()}`);
    return result;
  };
  /** A session of the sheet `ids` at seed 7. */
  const session = (connection: ReturnType<typeof lmsConnection>, passMarkPercent: number) =>
    sheetSession(connection, { ids, seed: 7, passMarkPercent })!;
  it('SCORM 1.2: every value accepted; read back from the runtime', () => {
    const api = new Scorm12API({ logLevel: 5 });
    api.LMSSetValue = noting(api.LMSSetValue.bind(api), () => api.LMSGetLastError());
    const s = session(lmsConnection({ version: '1.2', api: api as unknown as Scorm12Api }), 60);
    s.report(0, { id: 'quat-product', response: '0, 0, 0, 1', score: 1 });
    s.report(1, { id: 'rodrigues', response: '1, 2, 3', score: 0 });
    s.report(1, { id: 'rodrigues', response: '1, 2, 4', score: 2 / 3 });
    s.finish();
    expect(refused).toEqual([]);
    expect(api.cmi.core.lesson_status).toBe('incomplete');
    expect(api.cmi.core.score.raw).toBe('55.56');
    // 1.2's interactions are write-only to the SCO: read as the LMS reads them, from the runtime's JSON
    expect(Object.values(stored(api).interactions).map((i) => [i.id, i.result])).toEqual([
      ['quat-product', 'correct'],
      ['rodrigues', 'wrong'],
      ['rodrigues', '0.6667'], // partial credit: 1.2's decimal result
    ]);
  });
  it('SCORM 2004: every value accepted; completion, success, scaled score, learner_response', () => {
    const api = new Scorm2004API({ logLevel: 5 });
    api.SetValue = noting(api.SetValue.bind(api), () => api.GetLastError());
    const s = session(lmsConnection({ version: '2004', api: api as unknown as Scorm2004Api }), 50);
    for (const [i, id] of ids.entries()) s.report(i, { id, response: `answer ${i}`, score: [1, 7 / 9, 0][i]! });
    s.finish();
    expect(refused).toEqual([]);
    expect([api.cmi.completion_status, api.cmi.success_status]).toEqual(['completed', 'passed']);
    expect([api.cmi.score.raw, api.cmi.score.scaled]).toEqual(['59.26', '0.5926']); // (1 + 7/9 + 0) / 3
    expect(Object.values(stored(api).interactions).map((i) => [i.type, i.learner_response, i.result])).toEqual([
      ['other', 'answer 0', 'correct'],
      ['other', 'answer 1', '0.7778'], // partial credit: 2004's real result
      ['other', 'answer 2', 'incorrect'],
    ]);
  });
});
