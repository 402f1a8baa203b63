/** Shoemake's arc and turn as text, the arc with the decimals that make the turn read twice it (state.arcDecimals). */
import type { Formats } from '../../../ui/format';
import type { DecimalsRole } from '../../../i18n';
import { DEG } from '../../../math';
import { arcDecimals } from '../state';

export function doubledAngles(
  format: Formats,
  arcRad: number,
  turnRad: number,
  role: DecimalsRole,
): { readonly arc: string; readonly turn: string } {
  const inDegrees = format.angleUnit === 'deg';
  const extra = inDegrees ? 0 : 2; // radians are shown with 2 more decimals than degrees
  const shown = (rad: number) => (inDegrees ? rad / DEG : rad);
  const digits = arcDecimals(shown(arcRad), shown(turnRad), format.decimals(role) + extra) - extra;
  return {
    arc: format.withDecimals(role, digits).angle(arcRad / DEG, role),
    turn: format.angle(turnRad / DEG, role),
  };
}
