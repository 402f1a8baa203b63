/**
 * Three Euler angles typed in one field (the other end of a path): in the reader's unit, any angles within
 * ±10000° (as the URL takes them), kept as typed, as the sliders and the URL keep theirs. The euler and
 * interpolation pages share it.
 */
import { numbersField, type FieldAnswer } from './widgets';
import type { AngleUnit, Lang, Translate } from '../i18n';
import type { Vec3 } from '../math';

export interface EulerFieldOptions {
  readonly label: string;
  readonly t: Translate;
  readonly lang: Lang;
  readonly angleUnit: AngleUnit;
  /** The decimals shown in degrees (the field shows radians with its own). */
  readonly digits: number;
  /** The angles as typed, in degrees; returns what the field says under it (a note), or null. */
  readonly onCommit: (typedDeg: Vec3) => FieldAnswer;
}

export function eulerAnglesField(o: EulerFieldOptions): ReturnType<typeof numbersField> {
  return numbersField({
    label: o.label,
    count: 3,
    t: o.t,
    lang: o.lang,
    digits: o.digits,
    angleUnit: o.angleUnit,
    range: [-1e4, 1e4],
    onCommit: (values) => o.onCommit(values as unknown as Vec3),
  });
}
