/**
 * Inputs → new states: t, each key built from translation / Euler angles / scale / shear or typed as a 4×4, the key
 * decomposed.
 */
import { h } from '../../ui/dom';
import { shortNumber } from '../../ui/parse';
import { listSeparator } from '../../i18n';
import { angleSlider, matrixField, numbersField, select } from '../../ui/widgets';
import { scrubber } from '../../ui/scrub';
import { sameValue } from '../../ui/memo';
import type { PageContext } from '../../ui/page';
import { mat4, type Mat4, type Vec3 } from '../../math';
import { fromBuild, toBuild, withBuildAngle, withKeyRows, type Build, type Key, type State } from './state';

export interface Controls {
  readonly scrub: HTMLElement;
  readonly keys: readonly HTMLElement[];
  readonly polar: HTMLElement;
  update(state: State): void;
}

const GREEK = ['α', 'β', 'γ'] as const;
const SUB = { m1: '₁', m2: '₂' } as const;

/** One key frame's card: its Euler angles (kept in a compact embed), then translation, K and the whole 4×4. */
function keyCard(ctx: PageContext<State>, key: Key) {
  const { t, lang } = ctx;
  const sub = SUB[key];
  // The builder's own values while the key is the matrix it built (at a gimbal lock, or with a negative
  // scale typed, decomposing it again would give other values of the same matrix); else the key's QR.
  let build: Build = toBuild(ctx.getState()[key]);
  let built: Mat4 = ctx.getState()[key];
  const commit = (next: Build) => {
    build = next;
    built = fromBuild(next);
    ctx.setState({ ...ctx.getState(), [key]: built });
  };
  const sliders = GREEK.map((name, i) =>
    angleSlider({
      label: `${name}${sub}`,
      name: `${name}${sub}`,
      minDeg: i === 1 ? -90 : -180,
      maxDeg: i === 1 ? 90 : 180,
      t,
      lang,
      unit: ctx.angleUnit,
      onInput: (deg) => commit(withBuildAngle(build, i as 0 | 1 | 2, deg)),
    }),
  );
  const vectorField = (label: string, part: 'translation' | 'scale' | 'shear') =>
    numbersField({
      label,
      count: 3,
      t,
      lang,
      digits: 3,
      range: [-1e3, 1e3],
      onCommit: (values) => {
        commit({ ...build, [part]: values as unknown as Vec3 });
        return null;
      },
    });
  const translation = vectorField(t('affine.translation', { sub }), 'translation');
  const scale = vectorField(t('affine.scale', { sub }), 'scale');
  const shear = vectorField(t('affine.shear', { sub }), 'shear');
  const matrix = matrixField({
    label: t('affine.matrix', { sub }),
    size: 4,
    t,
    lang,
    digits: 4,
    onCommit: (rows) => {
      const next = withKeyRows(ctx.getState(), key, rows);
      if ('error' in next)
        return t('affine.projective', { row: rows[3]!.map((x) => shortNumber(x, lang)).join(listSeparator(lang)) });
      ctx.setState(next);
      return null;
    },
  });
  const headingId = `key-${key}-heading`;
  const el = h(
    'section',
    { class: 'card key', 'aria-labelledby': headingId },
    h('h2', { id: headingId, text: t('affine.key', { sub }) }),
    h('p', { class: 'explain', text: t('affine.builder', { sub }) }),
    ...sliders.map((s) => s.el),
    h('div', { class: 'secondary stack-fields' }, translation.el, scale.el, shear.el),
    h(
      'details',
      { class: 'secondary key-matrix' },
      h('summary', { text: t('affine.typeMatrix', { sub }) }),
      matrix.el,
      h('p', { class: 'hint', text: t('affine.elementsHint') }),
    ),
  );
  return {
    el,
    update(state: State) {
      const m = state[key];
      if (!sameValue(m, built)) {
        build = toBuild(m);
        built = m;
      }
      sliders.forEach((s, i) => s.set(build.eulerDeg[i]!));
      translation.set(build.translation);
      scale.set(build.scale);
      shear.set(build.shear);
      matrix.set(mat4.toRows(m));
    },
  };
}

export function createControls(ctx: PageContext<State>, polarReadout: HTMLElement): Controls {
  const { t, lang } = ctx;
  const tScrubber = scrubber({
    t,
    lang,
    playLabel: t('affine.play'),
    onT: (value) => ctx.setState({ ...ctx.getState(), t: value }),
  });
  const keys = (['m1', 'm2'] as const).map((key) => keyCard(ctx, key));
  const which = select<Key>(
    t('affine.decompose'),
    [
      { value: 'm1', text: 'M₁' },
      { value: 'm2', text: 'M₂' },
    ],
    (polar) => ctx.setState({ ...ctx.getState(), polar }),
  );
  return {
    scrub: tScrubber.el,
    keys: keys.map((k) => k.el),
    polar: h(
      'section',
      { class: 'card secondary', 'aria-labelledby': 'polar-heading' },
      h('h2', { id: 'polar-heading', text: t('affine.polarHeading') }),
      which.el,
      polarReadout,
    ),
    update(state) {
      tScrubber.set(state.t);
      for (const k of keys) k.update(state);
      which.set(state.polar);
    },
  };
}
