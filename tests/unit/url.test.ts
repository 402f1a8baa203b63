import { describe, expect, it } from 'vitest';
import { ParamReader } from '../../src/ui/url';

describe('URL numbers: the English rule, and a reason said right', () => {
  it('reads dot decimals with commas between, whatever the page language', () => {
    const read = new ParamReader(new URLSearchParams('euler=10.5,20,-30&t=0.25'));
    expect(read.numbers('euler', 3, [0, 0, 0], -1e4, 1e4)).toEqual([10.5, 20, -30]);
    expect(read.numbers('t', 1, [0], 0, 1)).toEqual([0.25]);
    expect(read.ignored).toEqual([]);
  });
  it('a decimal comma in a URL is two numbers: ignored, with a singular reason for one number', () => {
    const read = new ParamReader(new URLSearchParams('t=0,5&euler=1,2'));
    expect(read.numbers('t', 1, [0.5], 0, 1)).toEqual([0.5]);
    expect(read.numbers('euler', 3, [0, 0, 0], -1e4, 1e4)).toEqual([0, 0, 0]);
    expect(read.ignored).toEqual([
      { name: 't', reason: 'expected a number between 0 and 1' },
      { name: 'euler', reason: 'expected 3 numbers between −10000 and 10000' },
    ]);
  });
});
