/**
 * State → one scene and the numbers: the teapot moved by the mode's M one step at a time (two lanes
 * side by side for TR and RT, each with the world's axes at its origin), the path of its origin
 * (straight for a translation, an arc about the origin for a turn), the pivot or the barycenter;
 * then the mode's formulas with their numbers, and M as the lecture, three.js, gl-matrix and GLSL write it.
 */
import * as THREE from 'three';
import { createViewport, homeScreenBasis } from '../../render/viewport';
import { label, marker, worldAxes } from '../../render/objects';
import { trace } from '../../render/gimbal';
import { meshData, meshGeometry } from '../../render/meshes';
import { mat4ToThree } from '../../interop/three';
import { h, setText } from '../../ui/dom';
import { formula } from '../../ui/formula';
import { codeBlock } from '../../ui/code';
import { matrixReadout } from '../../ui/readout';
import { texColumn, texMatrix, texNumber } from '../../ui/tex';
import { decimalsFor } from '../../ui/parse';
import { siblingHref } from '../../ui/links';
import { formatAngle, formatMagnitude, formatNumber, formatTuple, type MessageKey } from '../../i18n';
import type { PageContext } from '../../ui/page';
import { mat3, mat4, vec3, type Mat4, type Vec3 } from '../../math';
import {
  MAX_VECTOR_DIGITS,
  MESH,
  chainOf,
  meshCentres,
  chainSnippet,
  LECTURE_EXERCISES,
  object3dSnippet,
  productsSnippet,
  stepsProduct,
  type Call,
  type Derived,
  type LaneId,
  type Mode,
  type State,
  type StepName,
} from './state';

/**
 * Each lane's colour: M₁ = TR blue, M₂ = RT purple (Okabe-Ito, darkened for text on white); the pivot's and the
 * centres'.
 */
export const COLOURS = {
  m1: '#0a5fa0',
  m2: '#9e3d7a',
  p0: '#a15c00',
  barycenter: '#007a5a',
  box: '#9e3d7a',
  reference: '#6b7280',
} as const;
const LANE_COLOUR: Record<LaneId, string> = {
  m1: COLOURS.m1,
  m2: COLOURS.m2,
  pivot: COLOURS.m1,
  barycenter: COLOURS.m1,
  inverse: COLOURS.m1,
};
const LANE_NAME: Record<LaneId, string> = { m1: 'M₁ = TR', m2: 'M₂ = RT', pivot: 'M', barycenter: 'M', inverse: 'M' };
/** Along the home view's right, TR on the left and RT on the right. */
const LANE_SPACING = 4.4;
const STEP_TEXT: Record<StepName, MessageKey> = {
  R: 'transforms.stepR',
  Rt: 'transforms.stepRt',
  T: 'transforms.stepT',
  Tminus: 'transforms.stepTminus',
  Tp0: 'transforms.stepTp0',
  Tminusp0: 'transforms.stepTminusp0',
  Tbar: 'transforms.stepTbar',
  Tminusbar: 'transforms.stepTminusbar',
  S: 'transforms.stepS',
  Sinv: 'transforms.stepSinv',
};
const MODE_HEADING: Record<Mode, MessageKey> = {
  order: 'transforms.orderHeading',
  pivot: 'transforms.pivotHeading',
  barycenter: 'transforms.baryHeading',
  inverse: 'transforms.inverseHeading',
};

const hex = (colour: string) => new THREE.Color(colour).getHex();
const setMatrix = (o: THREE.Object3D, m: Mat4) => {
  o.matrix.copy(mat4ToThree(m));
  o.matrixWorldNeedsUpdate = true;
};

/** A box on the home view's screen plane, in its right and up coordinates: minRight, minUp, maxRight, maxUp. */
type ScreenBox = readonly [number, number, number, number];
/** The world axes' lengths to try, the usual one first: its labels go where no teapot, point or name is. */
const AXIS_LENGTHS = [1.7, 1.4, 2.2, 2.6, 3.0, 3.4, 3.8, 4.2, 1.1, 0.8];
const AXIS_LENGTH = AXIS_LENGTHS[0]!;
/** Half a label on the home view (scene units, at the framed distance) and the gap to what it names. */
const LABEL_HALF = 0.16;

function coloured(text: string, colour: string): ReturnType<typeof label> {
  const tag = label(text, 'vector');
  tag.element.style.color = colour;
  return tag;
}

export interface View {
  readonly stage: HTMLElement;
  /** Where the controls put the t scrubber: first in the stage's card. */
  readonly scrubSlot: HTMLElement;
  readonly modeCard: HTMLElement;
  readonly storageCard: HTMLElement;
  readonly exercisesCard: HTMLElement;
  update(state: State, derived: Derived): void;
}

export function createView(ctx: PageContext<State>): View {
  const { t, lang, angleUnit } = ctx;
  const fmt = (x: number, d = 3) => formatNumber(x, lang, d);
  const tuple = (v: readonly number[], d = 3) => formatTuple(v, lang, d);
  const mag = (x: number) => formatMagnitude(x, lang, 2);
  /**
   * A length that may be tiny (a chord, a radius, how far R moves p₀): 4 significant figures, 1.745 × 10⁻⁶ rather than
   * 0.000.
   */
  const length = (x: number) => formatMagnitude(x, lang, 4);
  const tex = (x: number, d = 3) => texNumber(x, lang, d);
  const texVec = (v: readonly number[], d = 3) => texColumn(v, lang, d);
  /** A 4×4 as its blocks: the linear part | the translation, over 0 0 0 | 1. */
  const texBlock = (m: Mat4, d = 3) => {
    const rows = mat4.toRows(m);
    const body = rows
      .slice(0, 3)
      .map(
        (r) =>
          `${r
            .slice(0, 3)
            .map((x) => tex(x, d))
            .join(' & ')} & ${tex(r[3]!, d)}`,
      )
      .join(' \\\\ ');
    return `\\left(\\begin{array}{rrr|r} ${body} \\\\ \\hline 0 & 0 & 0 & 1\\end{array}\\right)`;
  };
  const colourTex = (colour: string, body: string) => `\\textcolor{${colour}}{${body}}`;

  // ---- the scene ----
  const viewport = createViewport(t, 2);
  const { right, up } = homeScreenBasis();
  const onScreen = (p: THREE.Vector3) => [p.dot(right), p.dot(up)] as const;
  const vertices = meshData(MESH).positions;
  /** Where the teapot placed by m covers the home view. */
  const teapotBox = (m: Mat4): ScreenBox => {
    const pts = vertices.map((c) => onScreen(new THREE.Vector3(...mat4.transformPoint(m, c))));
    return [
      Math.min(...pts.map((p) => p[0])),
      Math.min(...pts.map((p) => p[1])),
      Math.max(...pts.map((p) => p[0])),
      Math.max(...pts.map((p) => p[1])),
    ];
  };
  const pointBox = (p: THREE.Vector3, half = LABEL_HALF): ScreenBox => {
    const [x, y] = onScreen(p);
    return [x - half, y - half, x + half, y + half];
  };
  /** A label's point just above (side 1) or below (−1) the teapot placed by m, on screen. */
  const besideTeapot = (m: Mat4, side: 1 | -1): THREE.Vector3 => {
    const centre = new THREE.Vector3(...mat4.transformPoint(m, meshCentres().boxCentre));
    const box = teapotBox(m);
    const edge = side === 1 ? box[3] : box[1];
    return centre.addScaledVector(up, edge - onScreen(centre)[1] + side * 0.14);
  };
  /**
   * Each axis as long as the first length whose label is clear of the obstacles (its line and label scaled together).
   */
  const placeAxes = (axes: THREE.Group, obstacles: readonly ScreenBox[]) => {
    [0, 1, 2].forEach((i) => {
      const line = axes.children[2 * i]!,
        tag = axes.children[2 * i + 1]!;
      const direction = new THREE.Vector3().setComponent(i, 1);
      const at = (length: number) => direction.clone().multiplyScalar(length + 0.15);
      // how far the label is outside the nearest obstacle (negative: inside it)
      const clearance = (length: number) => {
        const [x, y] = onScreen(at(length));
        return Math.min(
          ...obstacles.map((b) =>
            Math.max(b[0] - LABEL_HALF - x, x - b[2] - LABEL_HALF, b[1] - LABEL_HALF - y, y - b[3] - LABEL_HALF),
          ),
        );
      };
      const length =
        AXIS_LENGTHS.find((l) => clearance(l) > 0) ??
        AXIS_LENGTHS.reduce((a, b) => (clearance(b) > clearance(a) ? b : a));
      line.scale.setScalar(length / AXIS_LENGTH);
      tag.position.copy(at(length));
    });
  };
  const teapot = meshGeometry(meshData(MESH));
  const ghostMaterial = new THREE.MeshBasicMaterial({
    color: 0x9aa0aa,
    transparent: true,
    opacity: 0.22,
    depthWrite: false,
  });
  const body = (colour: string, opacity = 1) => {
    const mesh = new THREE.Mesh(
      teapot,
      new THREE.MeshStandardMaterial({
        color: new THREE.Color(colour).lerp(new THREE.Color(0xffffff), 0.45),
        roughness: 0.55,
        side: THREE.DoubleSide,
        transparent: opacity < 1,
        opacity,
        depthWrite: opacity === 1,
      }),
    );
    mesh.matrixAutoUpdate = false;
    return mesh;
  };
  const lanes = [0, 1].map(() => {
    const group = new THREE.Group();
    const ghost = new THREE.Mesh(teapot, ghostMaterial);
    ghost.matrixAutoUpdate = false;
    const moving = body(COLOURS.m1);
    const path = trace(hex(COLOURS.m1));
    // the origin to where a turn starts and ends: it turns about the origin
    const radii = trace(hex(COLOURS.reference), true);
    const centre = marker(hex(COLOURS.m1), 0.05);
    const name = label('', 'method');
    const axes = worldAxes(AXIS_LENGTH);
    group.add(axes, ghost, moving, path.line, radii.line, centre, name);
    viewport.scene.add(group);
    return { group, axes, ghost, moving, path, radii, centre, name, id: null as LaneId | null };
  });
  // the pivot p₀ (or p̄), fixed; the same point carried along by M(t); R alone, in faint
  const pivotDot = marker(hex(COLOURS.p0), 0.06);
  const pivotTag = coloured('p₀', COLOURS.p0);
  const carried = marker(hex(COLOURS.p0), 0.04);
  const aloneArc = trace(hex(COLOURS.reference), true); // where R alone would carry p₀: about the origin
  const aloneDot = marker(hex(COLOURS.reference), 0.045);
  const aloneTag = coloured('R p₀', COLOURS.reference);
  const boxDot = marker(hex(COLOURS.box), 0.035);
  const boxTag = coloured('', COLOURS.box);
  // the bounding box itself, about the teapot where it starts: its centre is then plainly the box's, and p̄ is not
  const boxOutline = new THREE.LineSegments(
    new THREE.EdgesGeometry(new THREE.BoxGeometry(1, 1, 1)),
    new THREE.LineBasicMaterial({ color: hex(COLOURS.box), transparent: true, opacity: 0.55 }),
  );
  const atM = body(COLOURS.m1, 0.3); // inverse: the teapot at M, while it goes there and comes back
  const atMTag = coloured('M', COLOURS.m1);
  const startTag = coloured('', COLOURS.reference);
  lanes[0]!.group.add(
    pivotDot,
    pivotTag,
    carried,
    aloneArc.line,
    aloneDot,
    aloneTag,
    boxDot,
    boxTag,
    atM,
    atMTag,
    startTag,
    boxOutline,
  );

  // ---- the stage's card: t, what the step does, the mode's M ----
  const scrubSlot = h('div', {});
  const stepNote = h('p', { class: 'transforms-step', role: 'status' });
  const stageFormula = formula();
  const stageHeading = h('h2', {
    id: 'transforms-stage-heading',
    class: 'sr-only',
    text: t('transforms.stageHeading'),
  });
  const stage = h(
    'div',
    { class: 'stage' },
    viewport.el,
    h(
      'section',
      { class: 'card', 'aria-labelledby': 'transforms-stage-heading' },
      stageHeading,
      scrubSlot,
      stepNote,
      stageFormula.el,
    ),
  );

  // ---- the mode's card ----
  const modeHeading = h('h2', { id: 'transforms-mode-heading' });
  const intro = h('p', {});
  const formulaA = formula();
  const formulaB = formula();
  const noteA = h('p', { class: 'value' });
  const noteB = h('p', {});
  const formulaC = formula();
  const noteC = h('p', { class: 'value' });
  const warning = h('p', { class: 'warning' });
  const kind = h('p', { class: 'explain' });
  const modeCard = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'transforms-mode-heading' },
    modeHeading,
    intro,
    formulaA.el,
    formulaB.el,
    noteA,
    noteB,
    formulaC.el,
    noteC,
    warning,
    kind,
  );

  // ---- storage orders and three.js ----
  const storageIntro = h('p', {});
  let layoutShown = ctx.getState().layout;
  const readout = matrixReadout(t, lang, (layout) => ctx.setState({ ...ctx.getState(), layout }));
  const products = codeBlock(t, { label: t('transforms.productsCode') });
  const object3d = codeBlock(t, { label: t('transforms.object3dCode') });
  const chain = codeBlock(t, { label: t('transforms.chainCode') });
  const chainFormula = formula();
  const object3dNote = h('p', { class: 'explain' });
  const storageCard = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'transforms-storage-heading' },
    h('h2', { id: 'transforms-storage-heading', text: t('transforms.storageHeading') }),
    storageIntro,
    readout.el,
    h('h3', { text: t('transforms.productsHeading') }),
    h('p', { class: 'explain', text: t('transforms.productsIntro') }),
    products.el,
    h('h3', { text: t('transforms.object3dHeading') }),
    object3dNote,
    object3d.el,
    h('h3', { text: t('transforms.chainHeading') }),
    h('p', { class: 'explain', text: t('transforms.chainIntro') }),
    chain.el,
    chainFormula.el,
    h('h3', { text: t('transforms.slideHeading') }),
    h('p', { text: t('transforms.slideRemark') }),
    h('p', { class: 'explain', text: t('transforms.slidePrecise') }),
  );

  const exercisesCard = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'transforms-exercises-heading' },
    h('h2', { id: 'transforms-exercises-heading', text: t('transforms.exercisesHeading') }),
    h(
      'p',
      {},
      t('transforms.exercisesNote'),
      ' ',
      t('transforms.exercisesGo'),
      ' ',
      h('a', {
        href: `${siblingHref('exercises', lang, angleUnit)}&sheet=${LECTURE_EXERCISES.join(',')}`,
        text: t('transforms.exercisesLink'),
      }),
      '.',
    ),
  );

  /** The product a chain of calls builds, factor by factor (consecutive translations as one T(v)). */
  const texChain = (calls: readonly Call[], scale: number) => {
    const out: string[] = [];
    let v: [number, number, number] | null = null;
    const flush = () => {
      if (v) out.push(`T\\big(${v.map((x) => tex(x, 3)).join(lang === 'fr' ? ';\\,' : ',\\,')}\\big)`);
      v = null;
    };
    for (const c of calls) {
      if (c.kind === 'translate') {
        v ??= [0, 0, 0];
        v['XYZ'.indexOf(c.axis)] = c.amount;
      } else {
        flush();
        out.push(`R_${c.axis.toLowerCase()}(${texNumber(c.deg, lang, decimalsFor(c.deg, 2))}^\\circ)`);
      }
    }
    flush();
    if (scale !== 1) out.push(`S(${tex(scale, 3)})`);
    return out.length === 0 ? ['I'] : out;
  };
  /** A chain's product over as many lines as it takes (three factors a line): it must fit a 460 px card. */
  const texProduct = (name: string, factors: readonly string[], result: string) => {
    const lines: string[] = [];
    for (let i = 0; i < factors.length; i += 3)
      lines.push(`${i === 0 ? `\\mathtt{${name}.matrix} &= ` : '&\\quad '}${factors.slice(i, i + 3).join('\\,')}`);
    return factors.length <= 3 ? `${lines[0]} = ${result}` : `${lines.join('\\\\ ')}\\\\ &= ${result}`;
  };

  let shownParts: Derived['lanes'] | null = null;

  return {
    stage,
    scrubSlot,
    modeCard,
    storageCard,
    exercisesCard,
    update(state, d) {
      const mode = state.mode;
      const angle = formatAngle(d.angleDeg, lang, angleUnit, d.angleDigits);
      const { commute } = d.order;
      const heading = t(mode === 'order' && commute ? 'transforms.orderHeadingSame' : MODE_HEADING[mode]);
      const why = commute
        ? t(`transforms.orderWhy_${commute}`, {
            axis: tuple(d.order.axis),
            digits: MAX_VECTOR_DIGITS,
            chord: length(d.order.chord),
          })
        : '';

      // ---- the scene: what does not depend on t, when it changes ----
      if (shownParts !== d.lanes) {
        shownParts = d.lanes;
        const order = mode === 'order';
        lanes.forEach((l, i) => {
          const lane = d.lanes[i];
          l.group.visible = lane !== undefined;
          l.id = lane?.id ?? null;
          if (!lane) return;
          const colour = LANE_COLOUR[lane.id];
          l.group.position.copy(right).multiplyScalar(order ? (i - 0.5) * LANE_SPACING : 0);
          setMatrix(l.ghost, lane.start);
          (l.moving.material as THREE.MeshStandardMaterial).color.set(
            new THREE.Color(colour).lerp(new THREE.Color(0xffffff), 0.45),
          );
          (l.path.line.material as THREE.LineBasicMaterial).color.set(colour);
          (l.centre.material as THREE.MeshStandardMaterial).color.set(colour);
          l.path.set(lane.path);
          // each turn's start and end joined to the origin: the arc is about the origin, whatever was done before
          const per = (lane.path.length - 1) / lane.steps.length;
          const radii = lane.steps.flatMap((s, k) =>
            s.kind === 'rotate' ? [lane.path[k * per]!, [0, 0, 0] as Vec3, lane.path[(k + 1) * per]!] : [],
          );
          l.radii.set(radii.length > 0 && radii.some((p) => vec3.length(p) > 1e-9) ? radii : []);
          l.name.element.style.color = colour;
          setText(l.name.element, order ? LANE_NAME[lane.id] : '');
          l.name.visible = order;
          l.name.position.set(0, -1.45, 0);
        });
        const pivotLike = mode === 'pivot' || mode === 'barycenter';
        const point = mode === 'pivot' ? d.pivot.point : d.barycenter.point;
        for (const o of [pivotDot, pivotTag, carried]) o.visible = pivotLike;
        for (const o of [aloneArc.line, aloneDot, aloneTag]) o.visible = mode === 'pivot' && d.pivot.fixed === null; // R p₀ = p₀: no arc to draw
        for (const o of [boxDot, boxTag, boxOutline]) o.visible = mode === 'barycenter';
        for (const o of [atM, atMTag]) o.visible = mode === 'inverse';
        startTag.visible = mode !== 'order';
        (pivotDot.material as THREE.MeshStandardMaterial).color.set(mode === 'pivot' ? COLOURS.p0 : COLOURS.barycenter);
        (carried.material as THREE.MeshStandardMaterial).color.set(mode === 'pivot' ? COLOURS.p0 : COLOURS.barycenter);
        pivotTag.element.style.color = mode === 'pivot' ? COLOURS.p0 : COLOURS.barycenter;
        setText(pivotTag.element, mode === 'pivot' ? 'p₀' : 'p̄');
        pivotDot.position.set(...point);
        // p̄ and the box centre are 0.07 apart: their names on either side
        pivotTag.position.set(...point).add(new THREE.Vector3(mode === 'pivot' ? 0 : -0.28, 0.2, 0));
        if (mode === 'pivot') {
          aloneArc.set(d.pivot.aloneArc);
          aloneDot.position.set(...d.pivot.Rp);
          aloneTag.position
            .set(...d.pivot.Rp)
            .addScaledVector(right, -0.4)
            .add(new THREE.Vector3(0, 0.12, 0)); // off the y axis's name
        }
        if (mode === 'barycenter') {
          boxDot.position.set(...d.barycenter.boxCentre);
          boxOutline.position.set(...d.barycenter.boxCentre);
          boxOutline.scale.set(...vec3.sub(d.barycenter.mesh.boxMax, d.barycenter.mesh.boxMin));
          boxTag.position.set(...d.barycenter.boxCentre).add(new THREE.Vector3(0.35, -0.22, 0));
          setText(boxTag.element, t('transforms.boxCentreShort'));
        }
        if (mode === 'inverse') {
          setMatrix(atM, d.inverse.M);
          atMTag.position.copy(besideTeapot(d.inverse.M, 1));
        }
        const start = d.lanes[0]!.start;
        setText(startTag.element, t(mode === 'inverse' ? 'transforms.startInverse' : 'transforms.start'));
        startTag.position.copy(besideTeapot(start, -1));
        // the axes' labels clear of each teapot where it starts and ends, of the points and of their names
        lanes.forEach((l, i) => {
          const lane = d.lanes[i];
          if (!lane) return;
          const obstacles = [teapotBox(lane.start), teapotBox(mat4.multiply(stepsProduct(lane.steps, 1), lane.start))];
          if (order) obstacles.push(pointBox(l.name.position));
          if (i === 0) {
            const shown = [pivotDot, pivotTag, aloneDot, aloneTag, boxDot, boxTag, atMTag, startTag].filter(
              (o) => o.visible,
            );
            obstacles.push(...shown.map((o) => pointBox(o.position)));
            if (mode === 'inverse') obstacles.push(teapotBox(d.inverse.M));
          }
          placeAxes(l.axes, obstacles);
        });
        // what moves, centred on the view's target (the teapot may sit at t, far from the origin), and
        // kept whole by the home view: every lane's path with the teapot about it (a phone, a compact embed)
        const box = new THREE.Box3();
        lanes.forEach((l, i) => {
          const lane = d.lanes[i];
          if (!lane) return;
          for (const p of lane.path) box.expandByPoint(new THREE.Vector3(...p).add(l.group.position));
        });
        const centre = box.getCenter(new THREE.Vector3());
        for (const l of lanes) l.group.position.sub(centre);
        // the teapot about each point of the paths, as the home view sees it: a disc in its screen plane
        const reach = mode === 'inverse' ? Math.max(1, Math.abs(state.s)) : 1;
        const framed: [number, number, number][] = [];
        lanes.forEach((l, i) => {
          d.lanes[i]?.path.forEach((p, k) => {
            if (k % 8 !== 0) return;
            for (const [a, b] of [
              [1, 0],
              [-1, 0],
              [0, 1],
              [0, -1],
            ] as const) {
              framed.push(
                new THREE.Vector3(...p)
                  .add(l.group.position)
                  .addScaledVector(right, a * reach)
                  .addScaledVector(up, b * reach)
                  .toArray(),
              );
            }
          });
        });
        viewport.frame(framed);
      }
      lanes.forEach((l, i) => {
        const lane = d.lanes[i];
        if (!lane) return;
        const m = mat4.multiply(d.at[i]!, lane.start);
        setMatrix(l.moving, m);
        l.centre.position.set(...mat4.transformPoint(m, [0, 0, 0]));
      });
      if (mode === 'pivot' || mode === 'barycenter')
        carried.position.set(...mat4.transformPoint(d.at[0]!, mode === 'pivot' ? d.pivot.point : d.barycenter.point));
      viewport.requestRender();

      // ---- what the step does ----
      const { index, count } = d.phase;
      const step = d.lanes[0]!.steps[index]!;
      const stepText = (name: StepName) =>
        t(STEP_TEXT[name], { t: tuple(state.trans), s: fmt(state.s, 3), sInv: fmt(1 / state.s, 3), angle });
      const done = state.t === 1;
      const head = done ? t('transforms.stepDone') : t('transforms.stepOf', { k: index + 1, n: count });
      const body =
        mode === 'order'
          ? t(index === 0 ? 'transforms.orderRight' : commute ? 'transforms.orderLeftSame' : 'transforms.orderLeft', {
              m1: stepText(d.lanes[0]!.steps[index]!.name),
              m2: stepText(d.lanes[1]!.steps[index]!.name),
              why,
            })
          : stepText(step.name);
      const doneText =
        mode === 'order' && commute
          ? t('transforms.done_orderSame', { why })
          : t(`transforms.done_${mode}` as MessageKey);
      setText(stepNote, done ? `${head} ${doneText}` : `${head} ${body}`);
      viewport.describe(t('transforms.describe', { mode: heading, step: stepNote.textContent ?? '' }));

      // ---- the stage's formula: the mode's M with its numbers ----
      const R = d.R;
      switch (mode) {
        case 'order':
          stageFormula.set(
            `\\begin{aligned}${colourTex(COLOURS.m1, 'M_1 = TR')} &= \\left(\\begin{array}{c|c} R & t \\\\ \\hline 0 & 1\\end{array}\\right) = ${texBlock(d.order.TR)}\\\\[4pt]` +
              `${colourTex(COLOURS.m2, 'M_2 = RT')} &= \\left(\\begin{array}{c|c} R & Rt \\\\ \\hline 0 & 1\\end{array}\\right) = ${texBlock(d.order.RT)}\\end{aligned}`,
          );
          break;
        case 'pivot':
        case 'barycenter': {
          const p = mode === 'pivot' ? 'p_0' : '\\bar p';
          const parts = mode === 'pivot' ? d.pivot : d.barycenter;
          stageFormula.set(
            `\\begin{aligned}T(${p})\\,R\\,T(-${p}) &= \\left(\\begin{array}{c|c} R & ${p} - R\\,${p} \\\\ \\hline 0 & 1\\end{array}\\right)\\\\ &= ${texBlock(parts.M)}\\end{aligned}`,
          );
          break;
        }
        case 'inverse':
          stageFormula.set(
            `\\begin{aligned}M &= \\left(\\begin{array}{c|c} sR & t \\\\ \\hline 0 & 1\\end{array}\\right) = ${texBlock(d.inverse.M)}\\\\[4pt]` +
              `M^{-1} &= \\left(\\begin{array}{c|c} \\tfrac{1}{s} R^{\\mathsf T} & -\\tfrac{1}{s} R^{\\mathsf T} t \\\\ \\hline 0 & 1\\end{array}\\right) = ${texBlock(d.inverse.inverse)}\\end{aligned}`,
          );
          break;
      }

      // ---- the mode's card ----
      setText(modeHeading, heading);
      const Rtex = texMatrix(mat3.toRows(R), lang, 3);
      warning.hidden = true;
      setText(warning, '');
      switch (mode) {
        case 'order': {
          setText(intro, t('transforms.orderIntro'));
          formulaA.set(
            '\\begin{aligned}M_1 = TR &= \\left(\\begin{array}{c|c} I & t \\\\ \\hline 0 & 1\\end{array}\\right)\\left(\\begin{array}{c|c} R & 0 \\\\ \\hline 0 & 1\\end{array}\\right) = \\left(\\begin{array}{c|c} R & t \\\\ \\hline 0 & 1\\end{array}\\right)\\\\' +
              'M_2 = RT &= \\left(\\begin{array}{c|c} R & 0 \\\\ \\hline 0 & 1\\end{array}\\right)\\left(\\begin{array}{c|c} I & t \\\\ \\hline 0 & 1\\end{array}\\right) = \\left(\\begin{array}{c|c} R & Rt \\\\ \\hline 0 & 1\\end{array}\\right)\\end{aligned}',
          );
          const dg = d.order.digits;
          formulaB.set(`R = ${Rtex}\\quad t = ${texVec(state.trans, dg)}\\quad Rt = ${texVec(d.order.Rt, dg)}`);
          setText(noteA, t('transforms.orderCheck', { error: mag(d.order.productError) }));
          setText(
            noteB,
            commute
              ? t('transforms.orderSame', { why })
              : t('transforms.orderArc', {
                  Rt: tuple(d.order.Rt, dg),
                  angle,
                  axis: tuple(d.order.axis),
                  radius: length(d.order.radius),
                  chord: length(d.order.chord),
                  diff: tuple(vec3.sub(state.trans, d.order.Rt), dg),
                }),
          );
          formulaC.set(
            `TR - RT = \\left(\\begin{array}{c|c} 0 & t - Rt \\\\ \\hline 0 & 0\\end{array}\\right),\\quad t - Rt = ${texVec(vec3.sub(state.trans, d.order.Rt), dg)}`,
          );
          setText(noteC, '');
          setText(kind, t('transforms.orderRightToLeft'));
          break;
        }
        case 'pivot':
        case 'barycenter': {
          const pivot = mode === 'pivot';
          const parts = pivot ? d.pivot : d.barycenter;
          const p = pivot ? 'p_0' : '\\bar p';
          const name = pivot ? 'p₀' : 'p̄';
          if (pivot) {
            setText(intro, t('transforms.pivotIntro'));
            formulaA.set(
              `\\begin{aligned}T(${p})\\,R\\,T(-${p}) &= \\left(\\begin{array}{c|c} I & ${p} \\\\ \\hline 0 & 1\\end{array}\\right)\\left(\\begin{array}{c|c} R & 0 \\\\ \\hline 0 & 1\\end{array}\\right)\\left(\\begin{array}{c|c} I & -${p} \\\\ \\hline 0 & 1\\end{array}\\right)\\\\ &= \\left(\\begin{array}{c|c} R & ${p} - R\\,${p} \\\\ \\hline 0 & 1\\end{array}\\right)\\end{aligned}`,
            );
          } else {
            const b = d.barycenter;
            setText(intro, t('transforms.baryIntro', { n: b.mesh.count, t: tuple(state.trans) }));
            formulaA.set(
              `\\begin{aligned}\\bar p &= \\frac{1}{N}\\sum_{i=1}^{N} p_i = \\frac{1}{${b.mesh.count}}\\sum_{i=1}^{${b.mesh.count}} p_i = ${texVec(b.barycenter, 4)}\\\\ c_{\\text{box}} &= \\tfrac12\\,(\\min_i p_i + \\max_i p_i) = ${texVec(b.boxCentre, 4)}\\end{aligned}`,
            );
          }
          formulaB.set(
            `\\begin{aligned}${p} - R\\,${p} &= ${texVec(parts.point, parts.digits)} - ${texVec(parts.Rp, parts.digits)} = ${texVec(parts.offset, parts.digits)}\\end{aligned}`,
          );
          setText(
            noteA,
            t('transforms.fixedCheck', {
              p: name,
              Mp: tuple(parts.Mp, 4),
              error: mag(parts.fixedError),
              product: mag(parts.productError),
            }),
          );
          if (pivot && parts.fixed) {
            setText(
              noteB,
              t(`transforms.pivotFixed_${parts.fixed}`, {
                axis: tuple(d.order.axis),
                digits: MAX_VECTOR_DIGITS,
                moved: length(parts.moved),
              }),
            );
            formulaC.set(
              `R\\,p_0 = p_0 = ${texVec(parts.point)},\\quad M = \\left(\\begin{array}{c|c} R & p_0 - R\\,p_0 \\\\ \\hline 0 & 1\\end{array}\\right) = \\left(\\begin{array}{c|c} R & 0 \\\\ \\hline 0 & 1\\end{array}\\right)`,
            );
            setText(noteC, '');
            setText(kind, t('transforms.pivotSteps'));
          } else if (pivot) {
            setText(
              noteB,
              t('transforms.pivotAlone', { Rp: tuple(parts.Rp, parts.digits), moved: length(parts.moved) }),
            );
            formulaC.set(
              `R\\,p_0 = ${texVec(parts.Rp, parts.digits)} \\neq p_0 = ${texVec(parts.point, parts.digits)}`,
            );
            setText(noteC, '');
            setText(kind, t('transforms.pivotSteps'));
          } else {
            const b = d.barycenter;
            setText(
              noteB,
              t('transforms.baryDistance', {
                distance: fmt(b.distance, 4),
                mesh: tuple(b.mesh.barycenter, 4),
                box: tuple(b.mesh.boxCentre, 4),
              }),
            );
            formulaC.set(`\\lVert \\bar p - c_{\\text{box}} \\rVert = ${tex(b.distance, 4)}`);
            setText(noteC, '');
            setText(kind, t('transforms.baryKind'));
          }
          break;
        }
        case 'inverse': {
          const inv = d.inverse;
          setText(intro, t('transforms.inverseIntro'));
          formulaA.set(
            `\\begin{aligned}M^{-1} &= \\big(T(t)\\,R\\,S(s)\\big)^{-1} = S(\\tfrac1s)\\,R^{\\mathsf T}\\,T(-t)\\\\ &= \\left(\\begin{array}{c|c} \\tfrac{1}{s} R^{\\mathsf T} & -\\tfrac{1}{s} R^{\\mathsf T} t \\\\ \\hline 0 & 1\\end{array}\\right),\\quad \\tfrac1s = ${tex(1 / state.s, 4)}\\end{aligned}`,
          );
          formulaB.set(`\\mathtt{mat4.invert}(M) = ${texBlock(inv.numeric, 4)}`);
          setText(noteA, t('transforms.inverseCheck', { error: mag(inv.inverseError) }));
          setText(
            noteB,
            t('transforms.detNote', { s: fmt(state.s, 3), det: formatNumber(inv.det, lang, 4, 'scientific') }),
          );
          formulaC.set(`M\\,M^{-1} = ${texBlock(inv.product, 4)}`);
          setText(noteC, t('transforms.productCheck', { error: mag(inv.productError) }));
          if (inv.reflection) {
            warning.hidden = false;
            setText(
              warning,
              t('transforms.reflection', { s: fmt(state.s, 3), det: formatNumber(inv.det, lang, 4, 'scientific') }),
            );
          }
          setText(kind, t('transforms.inverseSteps'));
          break;
        }
      }

      // ---- storage orders, and three.js ----
      setText(storageIntro, t(mode === 'order' ? 'transforms.storageIntroOrder' : 'transforms.storageIntro'));
      layoutShown = state.layout;
      readout.set(mat4.toRows(d.M), layoutShown);
      products.set(productsSnippet(state, d, t).code);
      object3d.set(object3dSnippet(state, d, t).code);
      setText(
        object3dNote,
        t(
          mode === 'order'
            ? 'transforms.object3dOrder'
            : mode === 'inverse'
              ? 'transforms.object3dInverse'
              : 'transforms.object3dPivot',
        ),
      );
      const c = chainOf(state, d);
      chain.set(chainSnippet(c).code);
      chainFormula.set(
        `\\begin{aligned}${c.objects.map((o) => texProduct(o.name, texChain(o.calls, o.scale), o.label.replace('₁', '_1').replace('₂', '_2'))).join('\\\\[4pt]')}\\end{aligned}`,
      );
    },
  };
}
