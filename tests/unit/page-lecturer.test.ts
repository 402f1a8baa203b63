import { describe, expect, it } from 'vitest';
import { parseReportingUnknown } from '../../src/ui/page';
import { DEFAULT_STATE, derive, messageLine, parse, serialize } from '../../src/pages/lecturer/state';
import { iframeCode } from '../../src/ui/embed';

const read = (query: string) => parseReportingUnknown(parse, new URLSearchParams(query));

describe('lecturer page state (the embed builder)', () => {
  it('no parameter: Euler, compact, 1024 × 576 in the page’s language', () => {
    expect(read('')).toEqual({ state: DEFAULT_STATE, ignored: [] });
    expect(derive(DEFAULT_STATE).preset).toBe(1);
  });
  it('page, elang, compact, w, h round-trip', () => {
    const { state, ignored } = read('page=arcball&elang=fr&compact=0&w=700&h=400');
    expect(ignored).toEqual([]);
    expect(state).toEqual({
      page: 'arcball',
      embedLang: 'fr',
      compact: false,
      embedDisplay: 'normal',
      widthPx: 700,
      heightPx: 400,
    });
    expect(read(serialize(state).toString()).state).toEqual(state);
    expect(derive(state).preset).toBe(-1);
    expect(serialize(DEFAULT_STATE).has('elang')).toBe(false); // the page's own language by default
  });
  it('edisplay=projector: the embed’s display, round-trip; normal is left out of the URL; anything else reported', () => {
    const { state, ignored } = read('edisplay=projector');
    expect(ignored).toEqual([]);
    expect(state).toEqual({ ...DEFAULT_STATE, embedDisplay: 'projector' });
    expect(read(serialize(state).toString()).state).toEqual(state);
    expect(serialize(DEFAULT_STATE).has('edisplay')).toBe(false);
    expect(read('edisplay=big').ignored.map((i) => i.name)).toEqual(['edisplay']);
  });
  it('every bad value is reported and falls back', () => {
    const { state, ignored } = read('page=lecturer&elang=de&compact=yes&w=10&h=abc&x=1');
    expect(state).toEqual(DEFAULT_STATE);
    expect(ignored.map((i) => i.name).sort()).toEqual(['compact', 'elang', 'h', 'page', 'w', 'x']);
  });
  it('the iframe code: the pages’ own 16:9 form, or a chosen size; URL and title escaped', () => {
    expect(iframeCode('http://h/euler/?a=1&b=2', 'Euler', 'fluid')).toBe(
      '<iframe src="http://h/euler/?a=1&amp;b=2" title="Euler" width="100%" style="border:0;aspect-ratio:16/9" loading="lazy" allow="clipboard-write"></iframe>',
    );
    expect(iframeCode('x', 'a "b" <c>', { widthPx: 640, heightPx: 360 })).toBe(
      '<iframe src="x" title="a &quot;b&quot; &lt;c&gt;" width="640" height="360" style="border:0" loading="lazy" allow="clipboard-write"></iframe>',
    );
  });
  it('a message received is one line of text; anything not ours is not logged', () => {
    expect(messageLine({ type: 'rotations:resize', page: 'euler', height: 500 })).toBe(
      'rotations:resize {"page":"euler","height":500}',
    );
    expect(messageLine({ type: 'other' })).toBeNull();
    expect(messageLine('rotations:state')).toBeNull();
    expect(messageLine({ type: 'rotations:state', state: { s: 'x'.repeat(1000) } })!.length).toBe(400);
  });
});
