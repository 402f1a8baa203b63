/** The Euler-angle inputs both pages share: the convention (24, grouped) and three angle sliders α β γ. */
import { euler, type EulerConvention, type Vec3 } from '../math';
import { select, angleSlider } from './widgets';
import type { AngleUnit, Lang, Translate } from '../i18n';

const GREEK = ['α', 'β', 'γ'] as const;

export interface EulerInputs {
  readonly elements: HTMLElement[];
  update(convention: EulerConvention, anglesDeg: Vec3): void;
}

/** `unit`: the page's `ctx.angleUnit` (the fields show radians in 'rad'; values stay in degrees). */
export function eulerInputs(
  t: Translate,
  lang: Lang,
  onConvention: (c: EulerConvention) => void,
  onAngle: (index: 0 | 1 | 2, deg: number) => void,
  unit: AngleUnit = 'deg',
): EulerInputs {
  const conventionSelect = select<EulerConvention>(
    t('shared.convention'),
    euler.CONVENTIONS.map((c) => ({ value: c, text: c, group: c === c.toUpperCase() ? 'intrinsic' : 'extrinsic' })),
    onConvention,
  );
  const sliders = GREEK.map((name, i) =>
    angleSlider({
      label: name,
      name,
      minDeg: -180,
      maxDeg: 180,
      t,
      lang,
      unit,
      onInput: (deg) => onAngle(i as 0 | 1 | 2, deg),
    }),
  );
  let lastConvention: EulerConvention | undefined;
  return {
    elements: [conventionSelect.el, ...sliders.map((s) => s.el)],
    update(convention, anglesDeg) {
      conventionSelect.set(convention);
      if (convention !== lastConvention) {
        const [lo, hi] = euler.middleAngleRange(convention);
        sliders[1]!.setRange((lo * 180) / Math.PI, (hi * 180) / Math.PI);
        lastConvention = convention;
      }
      sliders.forEach((s, i) => s.set(anglesDeg[i]!));
    },
  };
}
