/** State → the gimbal, the lost axis, the traced paths, the lock diagnostics and the lecture's example at the lock. */
import * as THREE from 'three';
import { createViewport } from '../../render/viewport';
import { axisArrow, disposeObject, marker, rotatedBody, tracedPoint, worldAxes } from '../../render/objects';
import { createGimbal, trace } from '../../render/gimbal';
import { quatToThree, vec3ToThree } from '../../interop/three';
import { h, setText } from '../../ui/dom';
import { formula } from '../../ui/formula';
import { texMatrix, texNumber } from '../../ui/tex';
import {
  formatAngle,
  formatMagnitude,
  formatNumber,
  formatTuple,
  listSeparator,
  type AngleUnit,
  type Lang,
} from '../../i18n';
import type { PageContext } from '../../ui/page';
import { vec3, type EulerConvention, type Vec3 } from '../../math';
import { TIP, TRY_DEG, type Derived, type LockEntry, type State } from './state';

export const GREEK = ['α', 'β', 'γ'] as const;
const GREEK_TEX = ['\\alpha', '\\beta', '\\gamma'] as const;
const BODY_SCALE = 0.7;
const FRAME_LENGTH = 1.45 * BODY_SCALE; // the body's arrows x′, y′, z′
const EULER_PATH_COLOR = 0xe69f00; // orange, dashed
const SLERP_PATH_COLOR = 0x0a5fa0; // blue, solid
const LOST_AXIS_COLOR = 0x222222; // black: the one colour the axes, rings and paths do not use
const AXES = ['x', 'y', 'z'] as const;
const DEG = Math.PI / 180;
/** The slide's own example and closed form ("Limitations des angles d'Euler"), as it prints them. */
const SLIDE_TEX =
  '\\begin{aligned}&R_x(\\alpha)\\,R_y(\\pi/2)\\,R_z(\\gamma)\\\\&\\quad= \\begin{pmatrix} 0 & 0 & 1 \\\\ \\sin(\\alpha+\\gamma) & \\cos(\\alpha+\\gamma) & 0 \\\\ -\\cos(\\alpha+\\gamma) & \\sin(\\alpha+\\gamma) & 0 \\end{pmatrix}\\end{aligned}';
const TRY_VERDICT = { locked: 'euler.tryLocked', near: 'euler.tryNear', free: 'euler.tryFree' } as const;
const LOCK_RAD_TEX: Readonly<Record<number, string>> = { [-90]: '-\\pi/2', 0: '0', 90: '\\pi/2', 180: '\\pi' };

/** Angles in the reader's unit, as a tuple: `(30.0°, 60.0°, 20.0°)`. */
export function angleTuple(deg: readonly number[], lang: Lang, unit: AngleUnit, digits = 1): string {
  return `(${deg.map((x) => formatAngle(x, lang, unit, digits)).join(listSeparator(lang))})`;
}

/**
 * A light copy of the body's frame x′, y′, z′ and of its rod to the traced point, in a path's colour,
 * to be turned to that path's orientation at t: thin rods, of the meshes' shader program (a 1 px line
 * was lost among the rings).
 */
function ghostFrame(color: number): THREE.Group {
  const ends: Vec3[] = [[FRAME_LENGTH, 0, 0], [0, FRAME_LENGTH, 0], [0, 0, FRAME_LENGTH], TIP];
  const material = new THREE.MeshStandardMaterial({ color, emissive: color, emissiveIntensity: 0.5 });
  const ghost = new THREE.Group();
  for (const end of ends) {
    const to = vec3ToThree(end);
    const rod = new THREE.Mesh(new THREE.CylinderGeometry(0.011, 0.011, to.length(), 6), material);
    rod.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), to.clone().normalize());
    rod.position.copy(to).multiplyScalar(0.5);
    ghost.add(rod);
  }
  return ghost;
}

export interface View {
  readonly stage: HTMLElement;
  readonly lectureCard: HTMLElement;
  /** Readouts that the controls' cards show under their inputs. */
  readonly pathsReadout: HTMLElement;
  readonly tryReadout: HTMLElement;
  update(state: State, derived: Derived): void;
}

export function createView(ctx: PageContext<State>): View {
  const { t, lang, angleUnit } = ctx;
  const fmt = (x: number, d = 1) => formatNumber(x, lang, d);
  const angle = (deg: number, digits = 1) => formatAngle(deg, lang, angleUnit, digits);
  const angles = (deg: readonly number[]) => angleTuple(deg, lang, angleUnit);
  // a distance to the lock of 10⁻⁴° is not 0,00°: tiny non-zero values in × 10ⁿ form
  const distance = (deg: number) =>
    angleUnit === 'deg'
      ? `${formatNumber(deg, lang, 2, 'scientific')}°`
      : `${formatNumber(deg * DEG, lang, 4, 'scientific')} rad`;

  const viewport = createViewport(t, 2.45); // the outer ring and its labels
  viewport.scene.add(worldAxes(2.6));
  const eulerTrace = trace(EULER_PATH_COLOR, true);
  const slerpTrace = trace(SLERP_PATH_COLOR);
  const eulerMarker = marker(EULER_PATH_COLOR);
  const slerpMarker = marker(SLERP_PATH_COLOR);
  const lostAxis = axisArrow(2.15, LOST_AXIS_COLOR, 'n');
  // t shown on the body itself: its frame where each path has turned it by then (the body stays at α, β, γ)
  const eulerGhost = ghostFrame(EULER_PATH_COLOR);
  const slerpGhost = ghostFrame(SLERP_PATH_COLOR);
  viewport.scene.add(
    eulerTrace.line,
    slerpTrace.line,
    eulerMarker,
    slerpMarker,
    eulerGhost,
    slerpGhost,
    lostAxis.group,
  );
  let gimbal: ReturnType<typeof createGimbal> | null = null;
  let gimbalConvention: EulerConvention | null = null;
  const body = rotatedBody();
  body.scale.setScalar(BODY_SCALE);
  const tip = tracedPoint(0, vec3.length(TIP) / BODY_SCALE, 0x5a6270); // along +x, from the body's centre
  tip.quaternion.setFromUnitVectors(new THREE.Vector3(1, 0, 0), vec3ToThree(vec3.normalize(TIP)));
  body.add(tip);

  const ringsNote = h('p', { class: 'explain secondary' }); // a compact embed keeps the lock readout only
  const lockNote = h('p', { class: 'warning', role: 'status' });
  const distanceNote = h('p', { class: 'value' });
  const rankNote = h('p', { class: 'value' });
  const stage = h(
    'div',
    { class: 'stage' },
    viewport.el,
    h('div', { class: 'card' }, ringsNote, lockNote, distanceNote, rankNote),
  );

  const lectureIntro = h('p', {});
  const lectureFormula = formula();
  const lectureCheck = h('p', { class: 'value' });
  const lectureNote = h('p', { class: 'explain' });
  const slideNote = h('p', {});
  const slideFormula = formula();
  slideFormula.set(SLIDE_TEX);
  const lectureCard = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'lecture-heading' },
    h('h2', { id: 'lecture-heading', text: t('euler.lecture') }),
    lectureIntro,
    lectureFormula.el,
    lectureCheck,
    lectureNote,
    slideNote,
    slideFormula.el,
    h('p', { class: 'explain', text: t('euler.lecturePassive') }),
  );

  const pathEuler = h('p', {});
  const pathSlerp = h('p', {});
  const pathAt = h('p', { class: 'value' });

  const tryIntro = h('p', {});
  const tryRates = h('p', { class: 'value' });
  const tryExact = h('p', { class: 'value', role: 'status' });
  const tryVerdict = h('p', { class: 'explain' });

  return {
    stage,
    lectureCard,
    pathsReadout: h('div', {}, pathAt, pathEuler, pathSlerp),
    tryReadout: h('div', {}, tryIntro, tryRates, tryExact, tryVerdict),
    update(state, d) {
      if (gimbalConvention !== state.convention) {
        body.removeFromParent(); // the body moves on to the new rings; the old ones go, labels and all
        if (gimbal) disposeObject(gimbal.root);
        gimbal = createGimbal(d.ringFactors.map((f) => ({ axis: f.axis, name: GREEK[f.index]! })));
        gimbal.inner.add(body);
        viewport.scene.add(gimbal.root);
        gimbalConvention = state.convention;
      }
      gimbal!.set(d.ringAnglesRad, d.locked !== null);
      lostAxis.aim(d.lostAxis.axis);
      // scrubbing t hands back the same paths (derive is memoized): the traces keep them on the GPU
      eulerTrace.set(d.paths.euler);
      slerpTrace.set(d.paths.slerp);
      eulerMarker.position.set(...d.paths.at.euler);
      slerpMarker.position.set(...d.paths.at.slerp);
      eulerGhost.quaternion.copy(quatToThree(d.paths.at.eulerQ));
      slerpGhost.quaternion.copy(quatToThree(d.paths.at.slerpQ));
      viewport.requestRender();
      const named = state.anglesDeg.map((x, i) => `${GREEK[i]} = ${angle(x)}`).join(listSeparator(lang));
      viewport.describe(
        t('euler.describe', { conv: state.convention, angles: named, lock: d.locked ? t('euler.lockedShort') : '' }),
      );

      // what is left at the lock: outer ± inner, the outer angle being the leftmost factor's
      const [outer, inner] = d.intrinsic ? [0, 2] : [2, 0];
      const combination = `${GREEK[outer]} ${d.lock.sign > 0 ? '+' : '−'} ${GREEK[inner]}`;
      const rings = d.ringFactors.map((f) => `${GREEK[f.index]} (${AXES[f.axis]})`).join(' → ');
      const product = d.ringFactors.map((f) => `R${AXES[f.axis]}(${GREEK[f.index]})`).join(' ');
      setText(ringsNote, t(d.intrinsic ? 'euler.ringsIntrinsic' : 'euler.ringsExtrinsic', { rings, product }));
      setText(lockNote, d.locked ? t('euler.lockNow', { what: combination }) : '');
      setText(distanceNote, t('euler.lockDistance', { distance: distance(d.distanceShownDeg) }));
      // σ_max and σ_mid stay in [1, √2]; σ_min is the one whose scale matters
      const sigma = [fmt(d.sigma[0], 3), fmt(d.sigma[1], 3), formatMagnitude(d.sigma[2], lang, 3)].join(
        listSeparator(lang),
      );
      setText(rankNote, t(d.rank < 3 ? 'euler.rankSingular' : 'euler.rank', { rank: d.rank, sigma }));

      const lock = d.lock;
      const combinationTex = `${GREEK_TEX[outer]}${lock.sign > 0 ? '+' : '-'}${GREEK_TEX[inner]}`;
      const lockTex = angleUnit === 'deg' ? `${lock.middleDeg}^\\circ` : LOCK_RAD_TEX[lock.middleDeg]!;
      const factorTex = (f: { axis: number; index: number }) =>
        `R_${AXES[f.axis]}(${f.index === 1 ? lockTex : GREEK_TEX[f.index]})`;
      const entryTex = (e: LockEntry) => {
        if (e.coefficient === 0) return '0';
        const sign = e.coefficient < 0 ? '-' : '';
        return e.term === 'one' ? `${sign}1` : `${sign}\\${e.term}(${combinationTex})`;
      };
      const symbolic = `\\begin{pmatrix}${lock.entries.map((row) => row.map(entryTex).join(' & ')).join(' \\\\ ')}\\end{pmatrix}`;
      const valueTex =
        angleUnit === 'deg'
          ? `${texNumber(lock.combinationDeg, lang, 1)}^\\circ`
          : `${texNumber(lock.combinationDeg * DEG, lang, 3)}\\,\\mathrm{rad}`;
      const [first, middle] = d.ringFactors as [{ axis: number; index: number }, { axis: number; index: number }];
      lectureFormula.set(
        `\\begin{aligned}&${d.ringFactors.map(factorTex).join('\\,')} = R_${AXES[first.axis]}(${combinationTex})\\,${factorTex(middle)}\\\\` +
          `&\\quad= ${symbolic}\\\\&\\quad= ${texMatrix(lock.rows, lang, 3)}\\quad (${combinationTex} = ${valueTex})\\end{aligned}`,
      );
      setText(lectureIntro, t('euler.lectureIntro', { middle: `${GREEK[1]} = ${angle(lock.middleDeg, 0)}` }));
      setText(lectureCheck, t('euler.lectureCheck', { error: formatMagnitude(lock.closedFormError, lang, 2) }));
      setText(
        lectureNote,
        t(lock.sign > 0 ? 'euler.lectureSum' : 'euler.lectureDifference', {
          what: combination,
          value: angle(lock.combinationDeg),
        }),
      );
      setText(slideNote, t(lock.isSlide ? 'euler.lectureIsSlide' : 'euler.lectureSlide'));
      slideFormula.el.hidden = lock.isSlide;

      setText(
        pathEuler,
        t('euler.pathEuler', { turn: angle(d.paths.eulerTurnDeg), length: fmt(d.paths.eulerTipLength, 2) }),
      );
      setText(
        pathSlerp,
        t('euler.pathSlerp', { turn: angle(d.paths.slerpTurnDeg), length: fmt(d.paths.slerpTipLength, 2) }),
      );
      const at = d.paths.at;
      setText(
        pathAt,
        t('euler.at', {
          t: fmt(state.t, 2),
          euler: angle(at.eulerTurnDeg),
          slerp: angle(at.slerpTurnDeg),
          apart: angle(at.apartDeg),
        }),
      );

      const lost = d.lostAxis;
      const turn = angle(TRY_DEG);
      setText(
        tryIntro,
        t(d.locked ? 'euler.tryIntroLocked' : 'euler.tryIntro', { deg: turn, axis: formatTuple(lost.axis, lang, 3) }),
      );
      if (lost.rates) {
        const [a, b, c] = lost.rates.map((x) => fmt(x, 2));
        setText(
          tryRates,
          t('euler.tryRates', { a: a!, b: b!, c: c!, inverse: formatMagnitude(1 / d.sigma[2], lang, 3) }),
        );
      } else {
        setText(tryRates, t('euler.tryRatesNone', { sigma: formatMagnitude(d.sigma[2], lang, 3) }));
      }
      setText(tryExact, t('euler.tryExact', { deg: turn, angles: angles(lost.turnedDeg), jump: angle(lost.jumpDeg) }));
      setText(tryVerdict, t(TRY_VERDICT[lost.verdict], { deg: turn }));
    },
  };
}
