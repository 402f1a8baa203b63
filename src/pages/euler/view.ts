/** State → the gimbal, the traced paths, the lock diagnostics and the lecture's example. */
import { createViewport } from '../../render/viewport';
import { marker, rotatedBody, tracedPoint, worldAxes } from '../../render/objects';
import { createGimbal, trace } from '../../render/gimbal';
import { h, setText } from '../../ui/dom';
import { formula, texMatrix, texNumber } from '../../ui/formula';
import { formatNumber } from '../../i18n';
import type { PageContext } from '../../ui/page';
import type { EulerConvention } from '../../math';
import { TIP, TRY_DEG, type Derived, type State } from './state';

const GREEK = ['α', 'β', 'γ'] as const;
const BODY_SCALE = 0.7;
const EULER_PATH_COLOR = 0xe69f00; // orange, dashed
const SLERP_PATH_COLOR = 0x0a5fa0; // blue, solid
const AXES = ['x', 'y', 'z'] as const;

export interface View {
  readonly stage: HTMLElement;
  readonly lectureCard: HTMLElement;
  /** Readouts that the controls' cards show under their inputs. */
  readonly pathsReadout: HTMLElement;
  readonly tryReadout: HTMLElement;
  update(state: State, derived: Derived, previous: State | undefined): void;
}

export function createView(ctx: PageContext<State>): View {
  const { t, lang } = ctx;
  const fmt = (x: number, d = 1) => formatNumber(x, lang, d);
  const viewport = createViewport(t, 2.45); // the outer ring and its labels
  viewport.scene.add(worldAxes(2.6));
  const eulerTrace = trace(EULER_PATH_COLOR, true);
  const slerpTrace = trace(SLERP_PATH_COLOR);
  const eulerMarker = marker(EULER_PATH_COLOR);
  const slerpMarker = marker(SLERP_PATH_COLOR);
  viewport.scene.add(eulerTrace.line, slerpTrace.line, eulerMarker, slerpMarker);
  let gimbal: ReturnType<typeof createGimbal> | null = null;
  let gimbalConvention: EulerConvention | null = null;
  const body = rotatedBody();
  body.scale.setScalar(BODY_SCALE);
  body.add(tracedPoint(1.45, TIP[0] / BODY_SCALE, 0x5a6270)); // the traced point rides on x′, out beyond the rings' clutter

  const ringsNote = h('p', { class: 'explain' });
  const lockNote = h('p', { class: 'warning', role: 'status' });
  const distanceNote = h('p', { class: 'value' });
  const rankNote = h('p', { class: 'value' });
  const stage = h('div', { class: 'stage' }, viewport.el, h('div', { class: 'card' }, ringsNote, lockNote, distanceNote, rankNote));

  const lectureFormula = formula();
  const lectureNote = h('p', { class: 'explain' });
  const lectureCard = h('section', { class: 'card', 'aria-labelledby': 'lecture-heading' },
    h('h2', { id: 'lecture-heading', text: t('euler.lecture') }), lectureFormula.el, lectureNote);

  const pathEuler = h('p', {});
  const pathSlerp = h('p', {});
  const pathAt = h('p', { class: 'value' });

  const tryIntro = h('p', {});
  const tryResult = h('p', { class: 'value', role: 'status' });
  const tryVerdict = h('p', { class: 'explain' });

  return {
    stage, lectureCard,
    pathsReadout: h('div', {}, pathAt, pathEuler, pathSlerp),
    tryReadout: h('div', {}, tryIntro, tryResult, tryVerdict),
    update(state, d, previous) {
      if (gimbalConvention !== state.convention) {
        if (gimbal) viewport.scene.remove(gimbal.root);
        gimbal = createGimbal(d.ringFactors.map((f) => ({ axis: f.axis, name: GREEK[f.index]! })));
        gimbal.inner.add(body);
        viewport.scene.add(gimbal.root);
        gimbalConvention = state.convention;
      }
      gimbal!.set(d.ringAnglesRad, d.locked !== null);
      // the paths depend on the two orientations only: moving t (or playing it) leaves them on the GPU as they are
      if (!previous || previous.convention !== state.convention || previous.anglesDeg !== state.anglesDeg || previous.toDeg !== state.toDeg) {
        eulerTrace.set(d.paths.euler);
        slerpTrace.set(d.paths.slerp);
      }
      eulerMarker.position.set(...d.paths.at.euler);
      slerpMarker.position.set(...d.paths.at.slerp);
      viewport.requestRender();
      const angles = state.anglesDeg.map((x, i) => `${GREEK[i]} = ${fmt(x)}°`).join(', ');
      viewport.describe(t('euler.describe', { conv: state.convention, angles, lock: d.locked ? t('euler.lockedShort') : '' }));

      const rings = d.ringFactors.map((f) => `${GREEK[f.index]} (${AXES[f.axis]})`).join(' → ');
      const product = d.ringFactors.map((f) => `R${AXES[f.axis]}(${GREEK[f.index]})`).join(' ');
      setText(ringsNote, t(d.intrinsic ? 'euler.ringsIntrinsic' : 'euler.ringsExtrinsic', { rings, product }));
      setText(lockNote, d.locked ? t('euler.lockNow', { what: d.locked > 0 ? 'α + γ' : 'α − γ' }) : '');
      setText(distanceNote, t('euler.lockDistance', { distance: fmt(d.distanceToLockDeg, 2) }));
      setText(rankNote, t('euler.rank', { rank: d.rank, sigma: d.sigma.map((s) => formatNumber(s, lang, 3)).join(', ') }));

      const n = (x: number) => texNumber(x, lang, 1);
      lectureFormula.set(`\\begin{aligned}R_x(${texNumber(state.anglesDeg[0], lang, 1)}^\\circ)\\,R_y(90^\\circ)\\,R_z(${texNumber(state.anglesDeg[2], lang, 1)}^\\circ) &= ${texMatrix(d.lecture.rows, lang, 3)} \\\\ ` +
        `&= \\begin{pmatrix} 0 & 0 & 1 \\\\ \\sin(\\alpha+\\gamma) & \\cos(\\alpha+\\gamma) & 0 \\\\ -\\cos(\\alpha+\\gamma) & \\sin(\\alpha+\\gamma) & 0 \\end{pmatrix},\\quad \\alpha+\\gamma = ${n(d.lecture.sumDeg)}^\\circ\\end{aligned}`);
      setText(lectureNote, t('euler.lectureNote', { sum: fmt(d.lecture.sumDeg) }));

      setText(pathEuler, t('euler.pathEuler', { turn: fmt(d.paths.eulerTurnDeg), length: fmt(d.paths.eulerTipLength, 2) }));
      setText(pathSlerp, t('euler.pathSlerp', { turn: fmt(d.paths.slerpTurnDeg), length: fmt(d.paths.slerpTipLength, 2) }));
      const at = d.paths.at;
      setText(pathAt, t('euler.at', { t: fmt(state.t, 2), euler: fmt(at.eulerTurnDeg), slerp: fmt(at.slerpTurnDeg), apart: fmt(at.apartDeg) }));

      setText(tryIntro, t('euler.tryIntro', { deg: TRY_DEG, axis: `(${d.weakAxis.map((x) => fmt(x, 3)).join(lang === 'fr' ? ' ; ' : ', ')})` }));
      const [a, b, c] = d.attempt.deltaDeg.map((x) => fmt(x, 2));
      setText(tryResult, t('euler.tryResult', { a: a!, b: b!, c: c!, missed: fmt(d.attempt.missedDeg, 2), deg: TRY_DEG }));
      setText(tryVerdict, t(d.locked ? 'euler.tryLocked' : d.distanceToLockDeg < 10 ? 'euler.tryNear' : 'euler.tryFree'));
    },
  };
}
