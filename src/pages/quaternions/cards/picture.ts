/** A picture of q1: s in the unit ball (as the 3D view's start direction sees it), w on a gauge, and −q1. */
import { h, setText } from '../../../ui/dom';
import type { Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { vec3, type Vec3 } from '../../../math';
import type { Derived, State } from '../state';
import { card, line, quaternionFormats, svg } from './parts';
import { SCREEN_RIGHT, SCREEN_UP } from './stage';

/** A point of the ball as the 3D view's start direction sees it (orthographic), in SVG coordinates (y down). */
const project = (p: Vec3): [number, number] => [vec3.dot(p, SCREEN_RIGHT), -vec3.dot(p, SCREEN_UP)];
const GAUGE_X = 1.62;

/** The ball, its equator and axes, and the w gauge with its ticks. */
function ballAndGauge(ctx: PageContext<State>, picture: SVGSVGElement): void {
  const equator = Array.from({ length: 65 }, (_, i) =>
    project([Math.cos((i * Math.PI) / 32), 0, Math.sin((i * Math.PI) / 32)]).join(','),
  ).join(' ');
  picture.append(
    svg('circle', { cx: 0, cy: 0, r: 1, class: 'ball' }),
    svg('polyline', { points: equator, class: 'equator' }),
  );
  (['x', 'y', 'z'] as const).forEach((name, i) => {
    const end: Vec3 = [i === 0 ? 1 : 0, i === 1 ? 1 : 0, i === 2 ? 1 : 0];
    const [x1, y1] = project(vec3.scale(end, -1)),
      [x2, y2] = project(end),
      [lx, ly] = project(vec3.scale(end, 1.14));
    picture.append(
      svg('line', { x1, y1, x2, y2, class: `axis ${name}` }),
      svg('text', { x: lx, y: ly, class: `axis-name ${name}` }, name),
    );
  });
  picture.append(svg('line', { x1: GAUGE_X, y1: -1, x2: GAUGE_X, y2: 1, class: 'gauge' }));
  for (const w of [1, 0, -1]) {
    picture.append(
      svg('line', { x1: GAUGE_X - 0.05, y1: -w, x2: GAUGE_X + 0.05, y2: -w, class: 'gauge' }),
      svg('text', { x: GAUGE_X + 0.1, y: -w + 0.045, class: 'tick' }, ctx.format.number(w, 'whole')),
    );
  }
}

/** q1's s and −s in the ball, w and −w on the gauge. */
function points(u: readonly number[]): SVGElement[] {
  const [sx, sy] = project([u[0]!, u[1]!, u[2]!]);
  const dot = (x: number, y: number, filled: boolean) =>
    svg('circle', { cx: x, cy: y, r: 0.055, class: filled ? 'point' : 'point opposite' });
  const text = (x: number, y: number, value: string) =>
    svg('text', { x: x + 0.08, y: y - 0.06, class: 'point-name' }, value);
  const w = u[3]!;
  return [
    svg('line', { x1: -sx, y1: -sy, x2: sx, y2: sy, class: 'antipodes' }),
    dot(sx, sy, true),
    text(sx, sy, 'q₁'),
    dot(-sx, -sy, false),
    text(-sx, -sy, '−q₁'),
    dot(GAUGE_X, -w, true),
    text(GAUGE_X, -w, 'w₁'),
    dot(GAUGE_X, w, false),
    text(GAUGE_X, w, '−w₁'),
  ];
}

export function pictureCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const { tuple } = quaternionFormats(format);
  const ballGroup = svg('g', {});
  const picture = svg('svg', { viewBox: '-1.3 -1.22 3.25 2.44', class: 'quat-picture', role: 'img' });
  ballAndGauge(ctx, picture);
  picture.append(svg('text', { x: GAUGE_X, y: -1.1, class: 'tick', 'text-anchor': 'middle' }, 'w'), ballGroup);
  const pictureValues = line();
  const el = card(
    'picture-heading',
    t('quaternions.picture'),
    h('p', { text: t('quaternions.pictureIntro') }),
    h('div', { class: 'quat-picture-box' }, picture),
    pictureValues,
    h('p', { class: 'explain', text: t('quaternions.pictureMinus') }),
  );
  return {
    id: 'picture',
    el,
    update(_state, d) {
      const u = d.u1;
      const sPoint: Vec3 = [u[0], u[1], u[2]];
      ballGroup.replaceChildren(...points(u));
      const sText = tuple(sPoint),
        wText = format.number(u[3], 'entryFull', 'scientific');
      picture.setAttribute('aria-label', t('quaternions.pictureLabel', { s: sText, w: wText }));
      const length = format.number(vec3.length(sPoint), 'entryFull');
      setText(pictureValues, t('quaternions.pictureValues', { s: sText, length, w: wText }));
    },
  };
}
