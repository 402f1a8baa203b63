/**
 * State → the 3D view: the screen's disc (the plane z = 0, the unit circle being the ball's outline),
 * the lecture's projection surface over it, p₁ and p₂ with their projections and the rotation R
 * between them, the gesture's path, the object; an inset shows the screen as the user sees it.
 * Dragging the handles moves p₁, p₂; dragging the object turns it (ArcBall or spherical camera).
 */
import * as THREE from 'three';
import { createViewport, type PointerAt } from '../../render/viewport';
import { arcballControl, pointerInBall } from '../../render/arcball-control';
import { label, marker, rotatedBody, vectorArrow } from '../../render/objects';
import { trace } from '../../render/gimbal';
import { quatToThree } from '../../interop/three';
import { h, setText } from '../../ui/dom';
import { formula } from '../../ui/formula';
import { texNumber } from '../../ui/tex';
import { formatAngle, formatNumber, formatTuple, listSeparator } from '../../i18n';
import type { PageContext } from '../../ui/page';
import { axisAngle, quat, type Quat, type Vec2, type Vec3 } from '../../math';
import { SCREEN_RADIUS, sphericalTurn, surfaceHeight, type Derived, type State } from './state';

const DEG = Math.PI / 180;
const COLORS = {
  p1: 0x9a5b00,
  p2: 0xb2186b,
  axis: 0x222222,
  path: 0x5e3c99,
  keyboard: 0x00697a,
  screen: 0x3b4350,
  seam: 0x5a6270,
} as const;
const SPHERE_TINT = new THREE.Color(0x6f9fd8);
const HYPERBOLA_TINT = new THREE.Color(0xe0b25a);
/** The object inside the ball. */
const BODY_SCALE = 0.32;
/** How near (CSS px) to a handle a press grabs it: a fingertip. */
const GRAB_PX = 26;
/**
 * The screen's frame (x right, y up, z towards the viewer) laid in the world so that the surface's
 * height goes up: screen z is world y, screen y is world −z. The home view then sees the surface
 * from the side, its height plain.
 */
const SCREEN_IN_WORLD: Quat = quat.fromAxisAngle([1, 0, 0], -Math.PI / 2);
const toWorld = (q: Quat): Quat => quat.multiply(SCREEN_IN_WORLD, q);
const toScreen = (q: Quat): Quat => quat.multiply(quat.conjugate(SCREEN_IN_WORLD), q);
const css = (color: number) => `#${color.toString(16).padStart(6, '0')}`;

/** The surface z = f(d) over the disc d ≤ SCREEN_RADIUS, coloured by its branch, translucent. */
function projectionSurface(): THREE.Mesh {
  // 3 000 triangles look as smooth as 9 000 here, and every frame of a drag draws them twice (the view
  // and the inset): a software renderer took a third less time per frame with these
  const rings = 24,
    sectors = 64;
  const positions: number[] = [],
    colors: number[] = [],
    index: number[] = [];
  const shade = new THREE.Color();
  for (let i = 0; i <= rings; i++) {
    const d = (i / rings) * SCREEN_RADIUS;
    const z = surfaceHeight(d);
    const tint = d < Math.SQRT1_2 ? SPHERE_TINT : HYPERBOLA_TINT;
    shade.copy(tint).lerp(new THREE.Color(0xffffff), 0.25 * z);
    for (let j = 0; j <= sectors; j++) {
      const a = (2 * Math.PI * j) / sectors;
      positions.push(d * Math.cos(a), d * Math.sin(a), z);
      colors.push(shade.r, shade.g, shade.b);
      if (i < rings && j < sectors) {
        const k = i * (sectors + 1) + j;
        index.push(k, k + sectors + 1, k + 1, k + 1, k + sectors + 1, k + sectors + 2);
      }
    }
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  geometry.setAttribute('color', new THREE.Float32BufferAttribute(colors, 3));
  geometry.setIndex(index);
  return new THREE.Mesh(
    geometry,
    new THREE.MeshBasicMaterial({
      vertexColors: true,
      transparent: true,
      opacity: 0.32,
      side: THREE.DoubleSide,
      depthWrite: false,
    }),
  );
}

/** A circle of radius r at height z (about the z axis). */
const circle = (r: number, z: number, samples = 96): Vec3[] =>
  Array.from({ length: samples + 1 }, (_, i) => [
    r * Math.cos((2 * Math.PI * i) / samples),
    r * Math.sin((2 * Math.PI * i) / samples),
    z,
  ]);

/** The surface's profile along a direction: its shape at a glance, the seam included. */
const profile = (a: number): Vec3[] =>
  Array.from({ length: 61 }, (_, i) => {
    const d = (i / 60) * SCREEN_RADIUS;
    return [d * Math.cos(a), d * Math.sin(a), surfaceHeight(d)];
  });

export interface View {
  readonly stage: HTMLElement;
  readonly formulaCard: HTMLElement;
  /** Readouts that the controls' cards show. */
  readonly cursorsReadout: HTMLElement;
  update(state: State, derived: Derived): void;
  /** The keyboard's virtual cursor (screen units), or null when it is not in use. */
  showKeyboardCursor(p: Vec2 | null, pressed: boolean): void;
}

export function createView(
  ctx: PageContext<State>,
  on: {
    cursor(which: 'p1' | 'p2', p: Vec2): void;
    turn(next: Quat): void;
  },
): View {
  const { t, lang, angleUnit } = ctx;
  const tuple = (values: readonly number[]) => formatTuple(values, lang, 4);
  const angle = (deg: number, digits = 2) => formatAngle(deg, lang, angleUnit, digits);

  const viewport = createViewport(t, 1.7);
  const scene = new THREE.Group(); // the screen's frame
  scene.quaternion.copy(quatToThree(SCREEN_IN_WORLD));
  viewport.scene.add(scene);

  // ---- the screen and the surface over it ----
  const screen = new THREE.Mesh(
    new THREE.CircleGeometry(SCREEN_RADIUS, 96),
    new THREE.MeshBasicMaterial({
      color: 0xeef0f3,
      transparent: true,
      opacity: 0.7,
      side: THREE.DoubleSide,
      depthWrite: false,
    }),
  );
  const outline = trace(COLORS.screen);
  outline.set(circle(1, 0));
  const screenEdge = trace(0xa9afb8);
  screenEdge.set(circle(SCREEN_RADIUS, 0));
  const seam = trace(COLORS.seam, true);
  seam.set(circle(Math.SQRT1_2, Math.SQRT1_2));
  const profiles = [0, 1, 2, 3].map((k) => {
    const line = trace(0x8a93a0);
    line.set(profile((k * Math.PI) / 4));
    return line.line;
  });
  const xTag = label('x', 'x'),
    yTag = label('y', 'y');
  xTag.position.set(SCREEN_RADIUS + 0.12, 0, 0);
  yTag.position.set(0, SCREEN_RADIUS + 0.12, 0);
  const axes = trace(0xa9afb8);
  axes.set([
    [-SCREEN_RADIUS, 0, 0],
    [SCREEN_RADIUS, 0, 0],
    [0, 0, 0],
    [0, -SCREEN_RADIUS, 0],
    [0, SCREEN_RADIUS, 0],
  ]);
  scene.add(screen, outline.line, screenEdge.line, seam.line, ...profiles, projectionSurface(), xTag, yTag, axes.line);

  // ---- p₁, p₂, their projections and R ----
  const cursorParts = (color: number, name: string) => {
    const handle = marker(color, 0.075);
    const tag = label(name, 'vector');
    tag.element.style.color = css(color);
    const lift = trace(color, true);
    const onSurface = marker(color, 0.04);
    const direction = vectorArrow(color, 0.018);
    scene.add(handle, tag, lift.line, onSurface, direction.group);
    return { handle, tag, lift, onSurface, direction };
  };
  const parts = { p1: cursorParts(COLORS.p1, 'p₁'), p2: cursorParts(COLORS.p2, 'p₂') };
  const axisArrow = vectorArrow(COLORS.axis, 0.016);
  const arc = trace(COLORS.axis);
  const thetaTag = label('', 'vector');
  thetaTag.element.style.color = css(COLORS.axis);
  scene.add(axisArrow.group, arc.line, thetaTag);

  // ---- the gesture and the object ----
  const path = trace(COLORS.path);
  const gestureCursor = marker(COLORS.path, 0.05);
  const keyboardCursor = new THREE.Mesh(
    new THREE.TorusGeometry(0.09, 0.018, 10, 40),
    new THREE.MeshBasicMaterial({ color: COLORS.keyboard }),
  );
  keyboardCursor.visible = false;
  const body = rotatedBody();
  body.scale.setScalar(BODY_SCALE);
  scene.add(path.line, gestureCursor, keyboardCursor, body);

  // ---- the inset: the screen as the user sees it, looking along −z ----
  const screenCamera = new THREE.PerspectiveCamera(30, 1, 0.1, 50);
  screenCamera.position.set(0, 7.5, 0); // screen z is world y
  screenCamera.up.set(0, 0, -1); // screen y is world −z
  screenCamera.lookAt(0, 0, 0);
  viewport.inset({
    camera: screenCamera,
    label: t('arcball.screenInset'),
    place: (width, height) => {
      const side = Math.round(Math.min(width, height) * 0.34);
      return { x: 8, y: height - side - 8, width: side, height: side };
    },
  });

  // ---- dragging: the handles first (they sit inside the ball), then the object ----
  let current: { state: State; derived: Derived } | null = null;
  const camera = viewport.camera;
  const raycaster = new THREE.Raycaster();
  const screenPlane = new THREE.Plane(new THREE.Vector3(0, 1, 0), 0); // the world's image of z = 0
  const onScreen = (at: PointerAt): Vec2 | null => {
    if (!camera) return null;
    raycaster.setFromCamera(new THREE.Vector2(at.ndc[0], at.ndc[1]), camera);
    const world = raycaster.ray.intersectPlane(screenPlane, new THREE.Vector3());
    if (!world) return null;
    const hit = scene.worldToLocal(world);
    const d = Math.hypot(hit.x, hit.y);
    const k = d > SCREEN_RADIUS ? SCREEN_RADIUS / d : 1; // kept on the drawn screen
    return [hit.x * k, hit.y * k];
  };
  const handleAt = (at: PointerAt): 'p1' | 'p2' | null => {
    if (!camera || !current) return null;
    let best: 'p1' | 'p2' | null = null,
      bestPx = GRAB_PX;
    for (const which of ['p1', 'p2'] as const) {
      const p = current.state[which];
      const s = scene.localToWorld(new THREE.Vector3(p[0], p[1], 0)).project(camera);
      const px = Math.hypot(((s.x - at.ndc[0]) * at.size[0]) / 2, ((s.y - at.ndc[1]) * at.size[1]) / 2);
      if (px < bestPx) [best, bestPx] = [which, px];
    }
    return best;
  };
  let dragging: 'p1' | 'p2' | null = null;
  viewport.onDrag({
    grab(at) {
      dragging = handleAt(at);
      return dragging !== null;
    },
    move(at) {
      const p = dragging && onScreen(at);
      if (p) on.cursor(dragging!, p);
    },
    release() {
      dragging = null;
    },
    hover: (at) => handleAt(at) !== null,
  });
  // the spherical camera: (θ, φ) from the cursor's offset since the press, in the main view's frame
  let spherical: { from: Vec2; q0: Quat; view: Quat } | null = null;
  /** The pointer in the ball's units (its outline the unit circle), on the main view. */
  const inBall = (at: PointerAt): Vec2 | null => (camera ? pointerInBall(camera, at, [0, 0, 0], 1) : null);
  viewport.onDrag({
    grab(at) {
      const p = inBall(at);
      if (!current || current.state.mode !== 'spherical' || !p || Math.hypot(...p) > 1) return false;
      const c = camera!.quaternion;
      spherical = { from: p, q0: toWorld(current.derived.unitQ), view: [c.x, c.y, c.z, c.w] };
      return true;
    },
    move(at) {
      const p = inBall(at);
      if (!spherical || !p) return;
      const { from, q0, view } = spherical;
      const inWorld = quat.multiply(quat.multiply(view, sphericalTurn(from, p).turn), quat.conjugate(view));
      on.turn(toScreen(quat.multiply(inWorld, q0)));
    },
    release() {
      spherical = null;
    },
  });
  arcballControl(viewport, {
    radius: 1,
    orientation: () => toWorld(current?.derived.unitQ ?? [0, 0, 0, 1]),
    onTurn: (next) => on.turn(toScreen(next)),
  });

  // ---- the legend and the readouts ----
  const legendRow = (color: number, text: string) =>
    h('li', {}, h('span', { 'aria-hidden': 'true', style: `color:${css(color)}`, text: '━ ' }), text);
  const legend = h(
    'ul',
    { class: 'legend', 'aria-label': t('arcball.legend') },
    legendRow(COLORS.screen, t('arcball.legendScreen')),
    legendRow(0x6f9fd8, t('arcball.legendSurface')),
    legendRow(COLORS.p1, t('arcball.legendP1')),
    legendRow(COLORS.p2, t('arcball.legendP2')),
    legendRow(COLORS.axis, t('arcball.legendAxis')),
    legendRow(COLORS.path, t('arcball.legendPath')),
  );
  const stageCard = h('div', { class: 'card secondary' }, legend);
  const stage = h('div', { class: 'stage' }, viewport.el, stageCard);

  const projected = { p1: h('p', { class: 'value secondary' }), p2: h('p', { class: 'value secondary' }) }; // a compact embed keeps R
  const rotationNote = h('p', { class: 'value' });
  const cursorsReadout = h('div', {}, projected.p1, projected.p2, rotationNote);

  const algorithm = formula();
  const formulaCard = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'arcball-formula-heading' },
    h('h2', { id: 'arcball-formula-heading', text: t('arcball.algorithm') }),
    algorithm.el,
    h('p', { class: 'explain', text: t('arcball.algorithmNote') }),
    h('p', { class: 'explain', text: t('arcball.surfaceNote') }),
  );

  const tex = (x: number, digits = 4) => texNumber(x, lang, digits);
  const sep = lang === 'fr' ? ' \\,;\\, ' : ',\\ ';
  const texTuple = (v: readonly number[]) => `(${v.map((x) => tex(x)).join(sep)})`;
  const texAngle = (deg: number) =>
    angleUnit === 'deg' ? `${tex(deg, 2)}^\\circ` : `${tex(deg * DEG, 4)}\\,\\mathrm{rad}`;
  const dots = new THREE.Vector3();

  return {
    stage,
    formulaCard,
    cursorsReadout,
    showKeyboardCursor(p, pressed) {
      keyboardCursor.visible = p !== null;
      if (p) keyboardCursor.position.set(p[0], p[1], 0.005);
      keyboardCursor.scale.setScalar(pressed ? 0.7 : 1);
      viewport.requestRender();
    },
    update(state, d) {
      current = { state, derived: d };
      const b = d.between;
      for (const which of ['p1', 'p2'] as const) {
        const pr = which === 'p1' ? b.q1 : b.q2;
        const part = parts[which];
        const [x, y] = pr.p;
        part.handle.position.set(x, y, 0);
        part.tag.position.set(x, y - 0.17, 0);
        part.lift.set([[x, y, 0], pr.q]);
        part.onSurface.position.set(...pr.q);
        part.direction.set([0, 0, 0], pr.unit, `q̂${which === 'p1' ? '₁' : '₂'}`);
        const name = which === 'p1' ? 'p₁' : 'p₂';
        setText(
          projected[which],
          t('arcball.projected', {
            name,
            d: formatNumber(pr.d, lang, pr.dDigits),
            branch: t(pr.branch === 'sphere' ? 'arcball.onSphere' : 'arcball.onHyperbola'),
            q: tuple(pr.q),
            length:
              pr.lengthVsOne === 'one'
                ? t('arcball.lengthOne')
                : t('arcball.lengthLonger', { length: formatNumber(pr.length, lang, pr.lengthDigits) }),
            unit: tuple(pr.unit),
          }),
        );
      }
      const angleDeg = b.angleRad / DEG;
      if (b.axis) {
        axisArrow.set([0, 0, 0], vec(b.axis, 1.35), 'n');
        const samples = 32;
        const points = Array.from({ length: samples + 1 }, (_, i) =>
          axisAngle.rotate(b.q1.unit, b.axis!, (i / samples) * b.angleRad),
        );
        arc.set(points);
        const middle = points[samples / 2]!;
        thetaTag.position.copy(dots.set(...middle).multiplyScalar(1.14));
        setText(thetaTag.element, `θ = ${angle(angleDeg, 1)}`);
      }
      axisArrow.group.visible = b.axis !== null;
      arc.line.visible = thetaTag.visible = b.axis !== null;
      setText(
        rotationNote,
        b.axis ? t('arcball.rotation', { angle: angle(angleDeg), axis: tuple(b.axis) }) : t('arcball.rotationNone'),
      );

      const g = d.gesture;
      path.set(g.path.map((p) => [p[0], p[1], 0.004]));
      gestureCursor.position.set(g.cursor[0], g.cursor[1], 0.004);
      body.quaternion.copy(quatToThree(g.shown));

      const line = (i: 1 | 2) => {
        const pr = i === 1 ? b.q1 : b.q2;
        const sphere = pr.branch === 'sphere';
        const length = pr.lengthVsOne === 'one' ? '= 1' : `= ${tex(pr.length, pr.lengthDigits)} > 1`;
        return (
          `d_${i} &= \\lVert p_${i}\\rVert = ${tex(pr.d, pr.dDigits)} ${sphere ? '<' : '\\ge'} \\tfrac{1}{\\sqrt2}\\\\` +
          `q_${i} &= ${sphere ? `\\bigl(p_${i},\\ \\sqrt{1-d_${i}^2}\\bigr)` : `\\bigl(p_${i},\\ \\tfrac{1}{2d_${i}}\\bigr)`} = ${texTuple(pr.q)},\\quad \\lVert q_${i}\\rVert ${length}\\\\` +
          `\\hat q_${i} &= ${texTuple(pr.unit)}\\\\`
        );
      };
      algorithm.set(
        `\\begin{aligned}${line(1)}${line(2)}` +
          `n &= \\frac{\\hat q_1\\times\\hat q_2}{\\lVert\\hat q_1\\times\\hat q_2\\rVert} = ${b.axis ? texTuple(b.axis) : `\\text{—}\\quad (\\lVert\\hat q_1\\times\\hat q_2\\rVert = ${texNumber(b.crossLength, lang, 2, 'scientific')} \\le 10^{-9})`}\\\\` +
          `\\theta &= \\operatorname{atan2}(\\lVert\\hat q_1\\times\\hat q_2\\rVert,\\ \\hat q_1\\cdot\\hat q_2) = ${texAngle(angleDeg)}\\end{aligned}`,
      );

      viewport.describe(
        t('arcball.describe', {
          p1: tuple(state.p1),
          p2: tuple(state.p2),
          angle: angle(angleDeg),
          axis: b.axis ? tuple(b.axis) : '—',
          q: tuple(d.unitQ),
        }) + `${listSeparator(lang)}${t('arcball.screenInset')}`,
      );
      viewport.requestRender();
    },
  };
}

const vec = (v: Vec3, k: number): Vec3 => [v[0] * k, v[1] * k, v[2] * k];
