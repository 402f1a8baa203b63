import { describe, expect, it } from 'vitest';
import { splitRich } from '../../src/ui/text-with-tex';

describe('rich text: prose and TeX', () => {
  it('splits prose, inline $…$ and display $$…$$, in order', () => {
    expect(splitRich('With $\\alpha = 30^\\circ$, compute $$R = R_x(\\alpha)$$ then $v$.')).toEqual([
      { kind: 'text', text: 'With ' },
      { kind: 'inline', tex: '\\alpha = 30^\\circ' },
      { kind: 'text', text: ', compute ' },
      { kind: 'display', tex: 'R = R_x(\\alpha)' },
      { kind: 'text', text: ' then ' },
      { kind: 'inline', tex: 'v' },
      { kind: 'text', text: '.' },
    ]);
  });
  it('plain prose is one text piece, markup included, never anything else', () => {
    const hostile = '<img src=x onerror=alert(1)> & <script>alert(2)</script>';
    expect(splitRich(hostile)).toEqual([{ kind: 'text', text: hostile }]);
    expect(splitRich('a <b>$x$</b>')).toEqual([
      { kind: 'text', text: 'a <b>' },
      { kind: 'inline', tex: 'x' },
      { kind: 'text', text: '</b>' },
    ]);
  });
  it('a lone or empty dollar stays in the prose', () => {
    expect(splitRich('costs $5')).toEqual([{ kind: 'text', text: 'costs $5' }]);
    expect(splitRich('$$')).toEqual([{ kind: 'text', text: '$$' }]);
    expect(splitRich('')).toEqual([]);
    expect(splitRich('$x$$y$')).toEqual([
      { kind: 'inline', tex: 'x' },
      { kind: 'inline', tex: 'y' },
    ]);
  });
});
