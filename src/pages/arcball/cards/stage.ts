/**
 * The stage: the screen's disc (the plane z = 0, the unit circle being the ball's outline), the lecture's projection
 * surface over it, p₁ and p₂ with their projections and the rotation R between them, the gesture's path, the object;
 * an inset shows the screen as the user sees it. Dragging the handles moves p₁, p₂; dragging the object turns it
 * (ArcBall or spherical camera). Under it, the legend.
 */
import * as THREE from 'three';
import { createViewport, type Viewport } from '../../../render/viewport';
import { label, marker, pathTube, rotatedBody, vectorArrow } from '../../../render/objects';
import { trace } from '../../../render/gimbal';
import { quatToThree } from '../../../interop/three';
import { h, setText } from '../../../ui/dom';
import { listSeparator } from '../../../i18n';
import type { Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { axisAngle, DEG, vec3 } from '../../../math';
import type { Derived, Mode, State } from '../state';
import { addScreen, COLORS, css, SCREEN_IN_WORLD } from './scene';
import { doubledAngles } from './doubled';
import { dragCursors, dragObject } from './drags';

/** The object inside the ball. */
const BODY_SCALE = 0.32;

export interface Stage extends Card<State, Derived> {
  /** The screen's frame in the scene: a card's own piece of the scene (the keyboard's cursor) goes in it. */
  readonly screen: THREE.Group;
  readonly viewport: Viewport;
}

type Between = Derived['between'];

/** p₁ or p₂: its handle and name on the screen, the lift to its projection q, and q̂ from the centre. */
function cursorParts(screen: THREE.Group, color: number, name: string) {
  const handle = marker(color, 0.075);
  const tag = label(name, 'vector');
  tag.element.style.color = css(color);
  const lift = trace(color, true);
  const onSurface = marker(color, 0.04);
  const direction = vectorArrow(color, 0.018);
  screen.add(handle, tag, lift.line, onSurface, direction.group);
  return {
    set(pr: Between['q1'], hat: string) {
      const [x, y] = pr.p;
      handle.position.set(x, y, 0);
      tag.position.set(x, y - 0.17, 0);
      lift.set([[x, y, 0], pr.q]);
      onSurface.position.set(...pr.q);
      direction.set([0, 0, 0], pr.unit, hat);
    },
  };
}

/** Shoemake's turn drawn just outside the unit sphere, so that it shows beside the arc it doubles. */
const TURN_RADIUS = 1.1;
const ARC_SAMPLES = 32;
/** q̂₁ turned about n through `angleRad` in ARC_SAMPLES steps, at `radius`. */
const arcPoints = (b: Between, angleRad: number, radius = 1) =>
  Array.from({ length: ARC_SAMPLES + 1 }, (_, i) =>
    vec3.scale(axisAngle.rotate(b.q1.unit, b.axis!, (i / ARC_SAMPLES) * angleRad), radius),
  );

/**
 * R between q̂₁ and q̂₂: its axis n and the arc of its angle θ from q̂₁, hidden when R has no axis. In Shoemake's
 * mode the arc says "arc θ", and a tube from q̂₁ shows the object's turn, "turn 2θ", past q̂₂.
 */
function rotationParts(ctx: PageContext<State>, screen: THREE.Group) {
  const axisArrow = vectorArrow(COLORS.axis, 0.016);
  const arc = trace(COLORS.axis);
  const thetaTag = label('', 'vector');
  thetaTag.element.style.color = css(COLORS.axis);
  const turn = pathTube(COLORS.turn, 0.012);
  const turnEnd = marker(COLORS.turn, 0.035);
  const turnTag = label('', 'vector');
  turnTag.element.style.color = css(COLORS.turn);
  turnTag.element.classList.add('arcball-turn-label');
  thetaTag.element.classList.add('arcball-arc-label');
  screen.add(axisArrow.group, arc.line, thetaTag, turn.group, turnEnd, turnTag);
  const at = new THREE.Vector3();
  const angle = (rad: number) => ctx.format.angle(rad / DEG);
  let drawn: { b: Between; mode: Mode } | null = null;
  return {
    set(b: Between, mode: Mode) {
      // a drag of the object leaves p₁, p₂ (and between, memoized) as they were: nothing to redraw here
      if (drawn?.b === b && drawn.mode === mode) return;
      drawn = { b, mode };
      const shoemake = mode === 'shoemake' && b.axis !== null;
      if (b.axis) {
        axisArrow.set([0, 0, 0], vec3.scale(b.axis, 1.35), 'n');
        const points = arcPoints(b, b.angleRad);
        arc.set(points);
        thetaTag.position.copy(at.set(...points[ARC_SAMPLES / 2]!).multiplyScalar(1.14));
        const doubled = doubledAngles(ctx.format, b.angleRad, b.turnRad, 'angle');
        setText(
          thetaTag.element,
          shoemake ? ctx.t('arcball.arcLabel', { angle: doubled.arc }) : `θ = ${angle(b.angleRad)}`,
        );
        setText(turnTag.element, ctx.t('arcball.turnLabel', { angle: doubled.turn }));
      }
      if (shoemake) {
        const points = arcPoints(b, b.turnRad, TURN_RADIUS);
        turn.set(points);
        turnEnd.position.set(...points[ARC_SAMPLES]!);
        turnTag.position.copy(at.set(...points[ARC_SAMPLES]!).multiplyScalar(1.16));
      }
      axisArrow.group.visible = b.axis !== null;
      arc.line.visible = thetaTag.visible = b.axis !== null;
      turn.group.visible = turnEnd.visible = turnTag.visible = shoemake;
    },
  };
}

/** The gesture's path on the screen, its cursor at t, and the object as the page's mode turns it. */
function gestureParts(screen: THREE.Group) {
  const path = trace(COLORS.path);
  const cursor = marker(COLORS.path, 0.05);
  const body = rotatedBody();
  body.scale.setScalar(BODY_SCALE);
  screen.add(path.line, cursor, body);
  return {
    body,
    set(g: Derived['gesture']) {
      path.set(g.path.map((p) => [p[0], p[1], 0.004]));
      cursor.position.set(g.cursor[0], g.cursor[1], 0.004);
      body.quaternion.copy(quatToThree(g.shown));
    },
  };
}

/** The inset: the screen as the user sees it, looking along −z, in the bottom-left corner. */
function screenInset(ctx: PageContext<State>, viewport: Viewport): void {
  const screenCamera = new THREE.PerspectiveCamera(30, 1, 0.1, 50);
  screenCamera.position.set(0, 7.5, 0); // screen z is world y
  screenCamera.up.set(0, 0, -1); // screen y is world −z
  screenCamera.lookAt(0, 0, 0);
  viewport.inset({
    camera: screenCamera,
    label: ctx.t('arcball.screenInset'),
    place: (width, height, caption) => {
      // the screen's disc, square, under its caption: wide enough that the caption takes two lines at 1024×640
      const side = Math.round(Math.min(width, height) * 0.4);
      return { x: 8, y: height - side - caption - 8, width: side, height: side + caption };
    },
  });
}

function legend(ctx: PageContext<State>): HTMLElement {
  const { t } = ctx;
  const row = (color: number, text: string) =>
    h('li', {}, h('span', { 'aria-hidden': 'true', style: `color:${css(color)}`, text: '━ ' }), text);
  return h(
    'ul',
    { class: 'legend', 'aria-label': t('arcball.legend') },
    row(COLORS.screen, t('arcball.legendScreen')),
    row(COLORS.sphere, t('arcball.legendSurface')),
    row(COLORS.p1, t('arcball.legendP1')),
    row(COLORS.p2, t('arcball.legendP2')),
    row(COLORS.axis, t('arcball.legendAxis')),
    row(COLORS.turn, t('arcball.legendTurn')),
    row(COLORS.path, t('arcball.legendPath')),
  );
}

/** What the view shows, said: p₁, p₂, R and the object's q. */
function describe(ctx: PageContext<State>, state: State, d: Derived): string {
  const { t, format } = ctx;
  const tuple = (values: readonly number[]) => format.tuple(values, 'entryFull');
  const b = d.between;
  const text = t('arcball.describe', {
    p1: tuple(state.p1),
    p2: tuple(state.p2),
    angle: format.angle(b.angleRad / DEG, 'angleFine'),
    axis: b.axis ? tuple(b.axis) : '—',
    q: tuple(d.unitQ),
  });
  return `${text}${listSeparator(ctx.lang)}${t('arcball.screenInset')}`;
}

export function stageCard(ctx: PageContext<State>): Stage {
  const viewport = createViewport(ctx.t, 1.7);
  const screen = new THREE.Group(); // the screen's frame
  screen.quaternion.copy(quatToThree(SCREEN_IN_WORLD));
  viewport.scene.add(screen);
  addScreen(screen);
  const cursors = { p1: cursorParts(screen, COLORS.p1, 'p₁'), p2: cursorParts(screen, COLORS.p2, 'p₂') };
  const rotation = rotationParts(ctx, screen);
  const gesture = gestureParts(screen);
  screenInset(ctx, viewport);

  let shown: { state: State; derived: Derived } | null = null;
  dragCursors(ctx, viewport, screen, gesture.body, () => shown);
  dragObject(ctx, viewport, () => shown);

  const el = h('div', { class: 'stage' }, viewport.el, h('div', { class: 'card secondary' }, legend(ctx)));
  return {
    id: 'stage',
    el,
    screen,
    viewport,
    update(state, d) {
      shown = { state, derived: d };
      cursors.p1.set(d.between.q1, 'q̂₁');
      cursors.p2.set(d.between.q2, 'q̂₂');
      rotation.set(d.between, state.mode);
      gesture.set(d.gesture);
      viewport.describe(describe(ctx, state, d));
      viewport.requestRender();
    },
  };
}
