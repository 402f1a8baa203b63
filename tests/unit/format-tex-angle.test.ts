/** format.texAngle: an angle in degrees as TeX in the reader's unit, the role's decimals (two more in radians). */
import { describe, expect, it } from 'vitest';
import { formats } from '../../src/ui/format';
import { DECIMALS } from '../../src/i18n';

describe('format.texAngle', () => {
  it('degrees with the role’s decimals, radians with two more; a decimal comma in French', () => {
    expect(formats('en', 'deg').texAngle(61, 'angleFine')).toBe('61.00^\\circ');
    expect(formats('en', 'rad').texAngle(61, 'angleFine')).toBe(`${((61 * Math.PI) / 180).toFixed(4)}\\,\\mathrm{rad}`);
    expect(formats('fr', 'deg').texAngle(33.4321)).toBe('33{,}4^\\circ');
  });

  it('follows the table: a role changed changes the formula', () => {
    expect(formats('en', 'deg', { ...DECIMALS, angleFine: 3 }).texAngle(61, 'angleFine')).toBe('61.000^\\circ');
  });
});
