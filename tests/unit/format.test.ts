import { describe, expect, it } from 'vitest';
import { formatAngle, formatMagnitude, formatNumber, formatScientific, formatTuple } from '../../src/i18n';
import { texColumn, texNumber } from '../../src/ui/tex';

describe('the site’s number formatter', () => {
  it('fixed decimals in the sane range, a decimal comma and a real minus in French', () => {
    expect(formatNumber(0.87574, 'en')).toBe('0.8757');
    expect(formatNumber(-0.87574, 'fr')).toBe('−0,8757');
    expect(formatNumber(123456.7, 'en', 1)).toBe('123456.7');
  });
  it('× 10ⁿ past 10⁶, never a raw exponent', () => {
    expect(formatNumber(6.644630243886749e299, 'en')).toBe('6.6446 × 10²⁹⁹');
    expect(formatNumber(-2.9e6, 'fr', 2)).toBe('−2,90 × 10⁶');
    expect(formatNumber(1e20, 'en', 1)).toBe('1.00 × 10²⁰');
  });
  it('non-finite values are never shown as numbers', () => {
    expect(formatNumber(Infinity, 'en')).toBe('∞');
    expect(formatNumber(-Infinity, 'fr')).toBe('−∞');
    expect(formatNumber(NaN, 'en')).toBe('—');
    expect(formatMagnitude(NaN, 'en')).toBe('—');
  });
  it('a tiny non-zero value is 0 at fixed decimals, or × 10⁻ⁿ when its scale matters', () => {
    expect(formatNumber(1e-17, 'en')).toBe('0.0000');
    expect(formatNumber(-1e-17, 'en')).toBe('0.0000');
    expect(formatNumber(1e-200, 'en', 6, 'scientific')).toBe('1.0000 × 10⁻²⁰⁰');
    expect(formatNumber(0, 'en', 6, 'scientific')).toBe('0.000000');
  });
  it('magnitudes: significant figures, scientific outside [10⁻³, 10⁶)', () => {
    expect(formatMagnitude(2.220446049250313e-16, 'en')).toBe('2.22 × 10⁻¹⁶');
    expect(formatMagnitude(2.220446049250313e-16, 'fr')).toBe('2,22 × 10⁻¹⁶');
    expect(formatMagnitude(0.0123456, 'en')).toBe('0.0123');
    expect(formatMagnitude(1.5, 'en')).toBe('1.50');
    expect(formatMagnitude(0, 'en')).toBe('0');
    expect(formatScientific(-1.5e-7, 'en', 1)).toBe('−1.5 × 10⁻⁷');
  });
  it('tuples: commas in English, “ ; ” with a narrow no-break space in French', () => {
    expect(formatTuple([0.87574, -0.48192, 0], 'en')).toBe('(0.8757, −0.4819, 0.0000)');
    expect(formatTuple([0.87574, -0.48192, 0], 'fr')).toBe('(0,8757\u202f; −0,4819\u202f; 0,0000)');
  });
  it('angles in the reader’s unit', () => {
    expect(formatAngle(90, 'en', 'deg')).toBe('90.0°');
    expect(formatAngle(90, 'fr', 'rad')).toBe('1,571 rad');
    expect(formatAngle(1e-4, 'en', 'deg', 2, 'scientific')).toBe('1.00 × 10⁻⁴°');
    expect(formatAngle(1e-4, 'en', 'deg', 2)).toBe('0.00°');
  });
});

describe("small: 'scientific' in tuples and TeX: a tiny non-zero value is not shown as 0", () => {
  it('formatTuple and texNumber', () => {
    expect(formatTuple([1.234e-7, 0.5, 0], 'fr', 4, 'scientific')).toBe('(1,2340 × 10⁻⁷\u202f; 0,5000\u202f; 0,0000)');
    expect(formatTuple([1.234e-7, 0.5], 'en', 4)).toBe('(0.0000, 0.5000)');
    expect(texNumber(-1.234e-7, 'fr', 4, 'scientific')).toBe('-1{,}23\\times 10^{-7}');
    expect(texColumn([1, -0.5, 0], 'fr', 2)).toBe('\\begin{pmatrix}1{,}00 \\\\ -0{,}50 \\\\ 0{,}00\\end{pmatrix}');
    expect(texNumber(9.9996e-7, 'en', 4, 'scientific')).toBe('1.00\\times 10^{-6}');
    expect(texNumber(1e-7, 'en', 4)).toBe('0.0000');
  });
});
