import { describe, expect, it } from 'vitest';
import { ParamReader } from '../../src/ui/url';
import { translator } from '../../src/i18n';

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
    const en = translator('en');
    expect(read.ignored.map(({ name, reason }) => [name, en(reason.key, reason.vars)])).toEqual([
      ['t', 'expected a number between 0 and 1'],
      ['euler', 'expected 3 numbers between −10000 and 10000'],
    ]);
    expect(translator('fr')(read.ignored[1]!.reason.key, read.ignored[1]!.reason.vars)).toBe('il faut 3 nombres entre −10000 et 10000');
  });
});
