/** One key frame's card: its Euler angles (kept in a compact embed), then translation, K and the whole 4×4. */
import { h } from '../../../ui/dom';
import { shortNumber } from '../../../ui/parse';
import { listSeparator } from '../../../i18n';
import { angleSlider, matrixField, numbersField } from '../../../ui/widgets';
import { sameValue } from '../../../ui/memo';
import type { Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { mat4, type Mat4, type Vec3 } from '../../../math';
import {
  fromBuild,
  toBuild,
  withBuildAngle,
  withKeyRows,
  type Build,
  type Derived,
  type Key,
  type State,
} from '../state';

const GREEK = ['α', 'β', 'γ'] as const;
const SUB = { m1: '₁', m2: '₂' } as const;

/** The builder's inputs: α, β, γ, then translation, scale and shear; each commits a new build. */
function builderInputs(ctx: PageContext<State>, key: Key, build: () => Build, commit: (next: Build) => void) {
  const { t, lang, format } = ctx;
  const sub = SUB[key];
  const sliders = GREEK.map((name, i) =>
    angleSlider({
      label: `${name}${sub}`,
      name: `${name}${sub}`,
      minDeg: i === 1 ? -90 : -180,
      maxDeg: i === 1 ? 90 : 180,
      t,
      lang,
      unit: ctx.angleUnit,
      onInput: (deg) => commit(withBuildAngle(build(), i as 0 | 1 | 2, deg)),
    }),
  );
  const vectorField = (label: string, part: 'translation' | 'scale' | 'shear') =>
    numbersField({
      label,
      count: 3,
      t,
      lang,
      digits: format.decimals('entry'),
      range: [-1e3, 1e3],
      onCommit: (values) => {
        commit({ ...build(), [part]: values as unknown as Vec3 });
        return null;
      },
    });
  const translation = vectorField(t('affine.translation', { sub }), 'translation');
  const scale = vectorField(t('affine.scale', { sub }), 'scale');
  const shear = vectorField(t('affine.shear', { sub }), 'shear');
  return {
    sliders: sliders.map((s) => s.el),
    fields: h('div', { class: 'secondary stack-fields' }, translation.el, scale.el, shear.el),
    set(b: Build) {
      sliders.forEach((s, i) => s.set(b.eulerDeg[i]!));
      translation.set(b.translation);
      scale.set(b.scale);
      shear.set(b.shear);
    },
  };
}

/** The key typed as a whole 4×4 (row by row), in its details; a projective last row is refused. */
function matrixInput(ctx: PageContext<State>, key: Key) {
  const { t, lang, format } = ctx;
  const sub = SUB[key];
  const matrix = matrixField({
    label: t('affine.matrix', { sub }),
    size: 4,
    t,
    lang,
    digits: format.decimals('entryFull'),
    onCommit: (rows) => {
      const next = withKeyRows(ctx.getState(), key, rows);
      if ('error' in next)
        return t('affine.projective', { row: rows[3]!.map((x) => shortNumber(x, lang)).join(listSeparator(lang)) });
      ctx.setState(next);
      return null;
    },
  });
  return {
    el: h(
      'details',
      { class: 'secondary key-matrix' },
      h('summary', { text: t('affine.typeMatrix', { sub }) }),
      matrix.el,
      h('p', { class: 'hint', text: t('affine.elementsHint') }),
    ),
    set: (m: Mat4) => matrix.set(mat4.toRows(m)),
  };
}

export function keyCard(ctx: PageContext<State>, key: Key): Card<State, Derived> {
  const { t } = ctx;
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
  const builder = builderInputs(ctx, key, () => build, commit);
  const matrix = matrixInput(ctx, key);
  const headingId = `key-${key}-heading`;
  const el = h(
    'section',
    { class: 'card key', 'aria-labelledby': headingId },
    h('h2', { id: headingId, text: t('affine.key', { sub }) }),
    h('p', { class: 'explain', text: t('affine.builder', { sub }) }),
    ...builder.sliders,
    builder.fields,
    matrix.el,
  );
  return {
    id: `key-${key}`,
    el,
    update(state) {
      const m = state[key];
      if (!sameValue(m, built)) {
        build = toBuild(m);
        built = m;
      }
      builder.set(build);
      matrix.set(m);
    },
  };
}
