/**
 * State → two renders of one mesh side by side in one scene, same camera, same light: its normals
 * transformed by M (left, wrong) and by N = (M⁻¹)ᵀ (right). Both are shaded by our own shader from
 * the normal matrix src/math computes (never three.js's), so the wrong one is really drawn wrong.
 * Arrows n′ and t′ = M t at a few vertices; the derivation with the current numbers; the special
 * cases; the lecture's GLSL and three.js; det < 0 and singular M.
 */
import * as THREE from 'three';
import { createViewport } from '../../render/viewport';
import { label, marker, vectorArrow, type VectorArrow } from '../../render/objects';
import { meshGeometry, type MeshId } from '../../render/meshes';
import { mat4ToThree } from '../../interop/three';
import { h, setText } from '../../ui/dom';
import { formula } from '../../ui/formula';
import { texMatrix, texNumber } from '../../ui/tex';
import { codeBlock } from '../../ui/code';
import { METHOD_COLOURS, methodTag } from '../../ui/palette';
import { formatAngle, formatMagnitude, formatNumber, formatTuple, type MessageKey } from '../../i18n';
import type { PageContext } from '../../ui/page';
import { mat3, mat4, vec3, type Mat3, type Mat4, type Vec3 } from '../../math';
import {
  ANGLE_DIGITS,
  GLSL_LECTURE,
  SAMPLE_COUNT,
  glslFixed,
  SCREEN_UP as SCREEN_UP_DIR,
  glslMat3,
  threeSnippet,
  uniformSnippet,
  type CaseHere,
  type Derived,
  type State,
} from './state';

export const WRONG_COLOUR = METHOD_COLOURS.componentwise;
export const RIGHT_COLOUR = METHOD_COLOURS.slerp;
const TANGENT_COLOUR = METHOD_COLOURS.nlerp;
const MAX_COLOUR = METHOD_COLOURS.eulerLerp;
const ARROW_LENGTH = 0.42;
/** Where the light comes from (world), the viewport's sun: fixed, the same for both lanes. */
const LIGHT: Vec3 = vec3.normalize([4, 6, 5]);

const VERTEX_SHADER = /* glsl */ `
uniform mat4 uModel;
uniform mat3 uNormalMatrix;
varying vec3 vNormal;
varying vec3 vWorld;
void main() {
  vec4 world = uModel * vec4(position, 1.0);
  vWorld = world.xyz;
  vNormal = uNormalMatrix * normal; // the lane's normal matrix: M or (M^-1)^T, from src/math
  gl_Position = projectionMatrix * viewMatrix * world;
}`;

const FRAGMENT_SHADER = /* glsl */ `
uniform vec3 uLight;
uniform vec3 uColor;
varying vec3 vNormal;
varying vec3 vWorld;
void main() {
  float len = length(vNormal);
  vec3 n = len > 1e-12 ? vNormal / len : vec3(0.0); // a singular M may send a normal to 0
  vec3 toEye = normalize(cameraPosition - vWorld);
  float diffuse = max(dot(n, uLight), 0.0);
  float specular = diffuse > 0.0 ? pow(max(dot(n, normalize(uLight + toEye)), 0.0), 40.0) : 0.0;
  gl_FragColor = vec4(uColor * (0.16 + 0.84 * diffuse) + vec3(0.6 * specular), 1.0);
  #include <colorspace_fragment>
}`;

function laneMaterial(): THREE.ShaderMaterial {
  return new THREE.ShaderMaterial({
    vertexShader: VERTEX_SHADER,
    fragmentShader: FRAGMENT_SHADER,
    uniforms: {
      uModel: { value: new THREE.Matrix4() },
      uNormalMatrix: { value: new THREE.Matrix3() },
      uLight: { value: new THREE.Vector3(...LIGHT) },
      uColor: { value: new THREE.Color(0xd9dde4) },
    },
  });
}

export interface View {
  readonly stage: HTMLElement;
  readonly tableCard: HTMLElement;
  readonly derivationCard: HTMLElement;
  readonly casesCard: HTMLElement;
  readonly codeCard: HTMLElement;
  readonly mirrorCard: HTMLElement;
  /** Where the controls put the winding toggle: in the det < 0 card. */
  readonly flipSlot: HTMLElement;
  update(state: State, derived: Derived): void;
}

const CASE_TEXT: Record<CaseHere, MessageKey> = {
  singular: 'normals.hereSingular',
  rotation: 'normals.hereRotation',
  orthogonalMirror: 'normals.hereOrthogonalMirror',
  uniform: 'normals.hereUniform',
  eigenCube: 'normals.hereGeneralNoError',
  eigen: 'normals.hereEigen',
  nearlyEigen: 'normals.hereNearlyEigen',
  general: 'normals.hereGeneral',
};

export const MESH_NAME = {
  sphere: 'normals.meshSphere',
  torus: 'normals.meshTorus',
  cube: 'normals.meshCube',
  teapot: 'normals.meshTeapot',
} as const satisfies Record<MeshId, MessageKey>;

const hex = (colour: string) => new THREE.Color(colour).getHex();

export function createView(ctx: PageContext<State>): View {
  const { t, lang, angleUnit } = ctx;
  const fmt = (x: number, d = 3) => formatNumber(x, lang, d);
  const tuple = (v: readonly number[], d = 3) => formatTuple(v, lang, d);
  /** n′ · t′ and the products that should be 0: 4 decimals, below ZERO_COS shown as 0 (and called 0). */
  const cosine = (x: number) => (Number.isNaN(x) ? '—' : formatNumber(x, lang, 4));
  const angle = (deg: number, d = 1) => (Number.isNaN(deg) ? '—' : formatAngle(deg, lang, angleUnit, d));
  /** An angle said to be below 90°, with the decimals derive chose to keep it so (null: “< 90.00°”). */
  const below90 = (deg: number, digits: number | null) =>
    digits === null ? `< ${angle(90, ANGLE_DIGITS)}` : angle(deg, digits);
  const tex = (m: Mat3, d = 3) => texMatrix(mat3.toRows(m), lang, d);
  const texTuple = (v: readonly number[], d = 3, small: 'zero' | 'scientific' = 'zero') =>
    `(${v.map((x) => texNumber(x, lang, d, small)).join(lang === 'fr' ? ';\\ ' : ',\\ ')})`;
  const texZero = (x: number) => texNumber(x, lang, 4);
  const T = '^{\\mathsf T}';

  // ---- the scene: two lanes, left (by M) and right (by N), along the home view's right
  const viewport = createViewport(t, 1.2);
  const geometries = new Map<MeshId, THREE.BufferGeometry>();
  const geometryOf = (d: Derived) => {
    let g = geometries.get(d.mesh.id);
    if (!g) geometries.set(d.mesh.id, (g = meshGeometry(d.mesh)));
    return g;
  };
  const lanes = (['wrong', 'right'] as const).map((which) => {
    const colour = which === 'wrong' ? WRONG_COLOUR : RIGHT_COLOUR;
    const material = laneMaterial();
    const mesh = new THREE.Mesh(new THREE.BufferGeometry(), material);
    mesh.frustumCulled = false; // uModel moves it, not its matrixWorld: three.js's bounding sphere would be wrong
    const normals: VectorArrow[] = [],
      tangents: VectorArrow[] = [];
    for (let i = 0; i < SAMPLE_COUNT; i++) {
      normals.push(vectorArrow(hex(colour), 0.016));
      tangents.push(vectorArrow(hex(TANGENT_COLOUR), 0.012));
    }
    const worst = marker(hex(MAX_COLOUR), 0.055);
    const name = label('', `normals-lane ${which}`);
    name.element.style.color = colour;
    const arrows = new THREE.Group();
    arrows.add(...normals.map((a) => a.group), ...tangents.map((a) => a.group));
    viewport.scene.add(mesh, arrows, worst, name);
    return { which, material, mesh, arrows, normals, tangents, worst, name };
  });

  // ---- the stage's card: the two lanes named, the largest error, det
  const wrongName = t('normals.byM'),
    rightName = t('normals.byN');
  // the right render's name follows what it uses: N, or the cofactor matrix when M is singular
  const rightTag = methodTag(rightName, RIGHT_COLOUR),
    cofactorTag = methodTag(t('normals.byC'), RIGHT_COLOUR);
  cofactorTag.hidden = true;
  const maxLine = h('p', { class: 'normals-max' });
  const detLine = h('p', { class: 'value' });
  const stageWarning = h('p', { class: 'warning', role: 'status' });
  const stage = h(
    'div',
    { class: 'stage' },
    viewport.el,
    h(
      'section',
      { class: 'card', 'aria-labelledby': 'normals-lanes-heading' },
      h('h2', { id: 'normals-lanes-heading', class: 'sr-only', text: t('normals.lanesHeading') }),
      h('p', { class: 'normals-legend secondary' }, methodTag(wrongName, WRONG_COLOUR), ' ', rightTag, cofactorTag),
      h('p', { class: 'explain', text: t('normals.legend') }),
      maxLine,
      detLine,
      stageWarning,
    ),
  );

  // ---- the arrows as numbers
  const tableBody = h('tbody');
  const past90 = h('p', { class: 'explain' });
  const tableCard = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'normals-table-heading' },
    h('h2', { id: 'normals-table-heading', text: t('normals.tableHeading') }),
    h('p', { class: 'explain', text: t('normals.tableIntro') }),
    h(
      'div',
      { class: 'normals-scroll' },
      h(
        'table',
        { class: 'normals-table' },
        h('caption', { text: t('normals.tableCaption') }),
        h(
          'thead',
          {},
          h(
            'tr',
            {},
            h('th', { scope: 'col', text: t('normals.vertex') }),
            h('th', { scope: 'col' }, methodTag(t('normals.angleByM'), WRONG_COLOUR)),
            h('th', { scope: 'col' }, methodTag(t('normals.angleByN'), RIGHT_COLOUR)),
            h('th', { scope: 'col', text: t('normals.dotByM') }),
            h('th', { scope: 'col', text: t('normals.dotByN') }),
          ),
        ),
        tableBody,
      ),
    ),
    past90,
  );

  // ---- the derivation, live
  const derivationSteps = [formula(), formula(), formula(), formula()];
  const derivationNotes = derivationSteps.map(() => h('p', { class: 'explain' }));
  const wrongFormula = formula();
  const wrongNote = h('p', { class: 'explain' });
  const derivationCard = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'normals-derivation-heading' },
    h('h2', { id: 'normals-derivation-heading', text: t('normals.derivationHeading') }),
    h('p', { class: 'explain', text: t('normals.derivationIntro') }),
    h('ol', { class: 'steps' }, ...derivationSteps.map((f, i) => h('li', {}, derivationNotes[i]!, f.el))),
    h('h3', { text: t('normals.wrongHeading') }),
    wrongFormula.el,
    wrongNote,
  );

  // ---- the special cases
  const caseRotation = h('p', {}),
    caseUniform = h('p', {}),
    caseTranslation = h('p', {}),
    caseHere = h('p', { class: 'normals-here' });
  const casesCard = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'normals-cases-heading' },
    h('h2', { id: 'normals-cases-heading', text: t('normals.casesHeading') }),
    caseHere,
    caseRotation,
    caseUniform,
    caseTranslation,
    h('p', { class: 'explain', text: t('normals.slideRemark') }),
  );

  // ---- code: the lecture's GLSL, what to write, the uniform, three.js
  const lectureCode = codeBlock(t, { label: t('normals.glslLecture') });
  lectureCode.set(GLSL_LECTURE);
  const wNote = h('p', {});
  const fixedCode = codeBlock(t, { label: t('normals.glslFixed') });
  fixedCode.set(glslFixed(lang));
  const uniformCode = codeBlock(t, { label: t('normals.glslUniform') });
  const threeCode = codeBlock(t, { label: t('normals.threeCode') });
  const codeCard = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'normals-code-heading' },
    h('h2', { id: 'normals-code-heading', text: t('normals.codeHeading') }),
    lectureCode.el,
    wNote,
    fixedCode.el,
    h('p', { class: 'explain', text: t('normals.fixedWhy') }),
    uniformCode.el,
    threeCode.el,
    h('p', { text: t('normals.threeOwn') }),
  );

  // ---- det < 0 and singular M
  const mirrorState = h('p', { class: 'normals-here' });
  const mirrorText = h('p', { text: t('normals.mirrorText') });
  const flipSlot = h('div', {});
  const mirrorSeen = h('p', { class: 'warning' });
  const singularText = h('p', {});
  const singularFormula = formula();
  const mirrorCard = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'normals-mirror-heading' },
    h('h2', { id: 'normals-mirror-heading', text: t('normals.mirrorHeading') }),
    mirrorState,
    mirrorText,
    flipSlot,
    mirrorSeen,
    h('h3', { text: t('normals.singularHeading') }),
    singularText,
    singularFormula.el,
  );

  let shownGeometry: MeshId | null = null;
  let shownMatrices: Derived | null = null;

  return {
    stage,
    tableCard,
    derivationCard,
    casesCard,
    codeCard,
    mirrorCard,
    flipSlot,
    update(state, d) {
      const singular = d.kind === 'singular';
      // ---- the scene, only when the matrices changed
      if (shownGeometry !== d.mesh.id) {
        shownGeometry = d.mesh.id;
        for (const lane of lanes) lane.mesh.geometry = geometryOf(d);
      }
      const side = d.det < 0 && state.flip ? THREE.BackSide : THREE.FrontSide;
      for (const lane of lanes) {
        if (lane.material.side !== side) {
          lane.material.side = side;
          lane.material.needsUpdate = true;
        }
      }
      for (const lane of lanes) lane.arrows.visible = state.arrows;
      if (shownMatrices !== d) {
        shownMatrices = d;
        const { offset, halfHeight } = d.layout;
        lanes.forEach((lane, li) => {
          const sign = li === 0 ? -1 : 1;
          const shift = vec3.scale(offset, sign);
          const model: Mat4 = mat4.compose(shift, d.drawn);
          (lane.material.uniforms.uModel!.value as THREE.Matrix4).copy(mat4ToThree(model));
          // GLSL takes a mat3 column by column (three.js uploads Matrix3.elements as they are)
          // over their largest entry: float32 neither over- nor underflows
          (lane.material.uniforms.uNormalMatrix!.value as THREE.Matrix3).fromArray(glslMat3(d.laneNormals[lane.which]));
          const at = (p: Vec3): Vec3 => vec3.add(shift, p);
          lane.normals.forEach((arrow, i) => {
            const s = d.samples[i];
            const n = s ? (lane.which === 'wrong' ? s.Mn : s.Nn) : null;
            arrow.group.visible = !!s && !!n && vec3.length(n) > 0;
            if (!s || !n || vec3.length(n) === 0) return;
            const from = at(s.Mp);
            // the arrow's number on the view, its angles in the table: eight angle labels cluttered both renders
            arrow.set(
              from,
              vec3.add(from, vec3.scale(vec3.normalize(n), ARROW_LENGTH)),
              lane.which === 'right' ? String(i + 1) : '',
            );
          });
          lane.tangents.forEach((arrow, i) => {
            const s = d.samples[i];
            arrow.group.visible = !!s && vec3.length(s.Mt) > 0;
            if (!s || vec3.length(s.Mt) === 0) return;
            const from = at(s.Mp);
            arrow.set(from, vec3.add(from, vec3.scale(vec3.normalize(s.Mt), ARROW_LENGTH)), '');
          });
          lane.worst.visible = d.maxError !== null;
          if (d.maxError) lane.worst.position.set(...at(d.maxError.Mp));
          lane.name.position.set(...vec3.add(shift, vec3.scale(SCREEN_UP_DIR, halfHeight + ARROW_LENGTH + 0.3)));
          setText(
            lane.name.element,
            t(lane.which === 'wrong' ? 'normals.viewByM' : singular ? 'normals.viewByC' : 'normals.viewByN'),
          );
        });
        rightTag.hidden = singular;
        cofactorTag.hidden = !singular;
        // both meshes whole in the home view, tightly: their own drawn points (not their boxes' corners, which
        // project wider) and the arrows' tips, so the two renders fill the view (a phone, a compact embed)
        const stride = Math.max(1, Math.floor(d.mesh.positions.length / 600));
        const corners: [number, number, number][] = [];
        for (const sign of [-1, 1]) {
          const shift = vec3.scale(offset, sign);
          for (let i = 0; i < d.mesh.positions.length; i += stride)
            corners.push(
              vec3.add(shift, mat3.transformVector(d.drawn, d.mesh.positions[i]!)) as unknown as [
                number,
                number,
                number,
              ],
            );
          for (const s of d.samples)
            for (const n of [s.Mn, s.Nn, s.Mt]) {
              if (vec3.length(n) > 0)
                corners.push(
                  vec3.add(vec3.add(shift, s.Mp), vec3.scale(vec3.normalize(n), ARROW_LENGTH)) as unknown as [
                    number,
                    number,
                    number,
                  ],
                );
            }
        }
        viewport.frame(corners);
      }
      viewport.requestRender();
      const maxError = d.maxError ? below90(d.maxError.deg, d.claims.maxErrorDigits) : '—';
      viewport.describe(t('normals.describe', { mesh: t(MESH_NAME[state.mesh]), error: maxError }));

      // ---- the stage card
      setText(
        maxLine,
        d.maxError
          ? t('normals.maxError', { angle: maxError, vertex: d.maxError.index + 1, count: d.mesh.positions.length })
          : t('normals.maxErrorNone'),
      );
      const det = formatNumber(d.det, lang, 4, 'scientific');
      setText(
        detLine,
        `det M = ${det}${d.claims.drawnScaled ? ` · ${t('normals.drawnAt', { k: formatMagnitude(d.layout.k, lang, 3) })}` : ''}`,
      );
      setText(
        stageWarning,
        singular
          ? t('normals.stageSingular')
          : d.kind === 'mirror'
            ? t(state.flip ? 'normals.stageMirror' : 'normals.stageMirrorUnfixed')
            : '',
      );

      // ---- the table
      tableBody.replaceChildren(
        ...d.samples.map((s, i) =>
          h(
            'tr',
            {},
            h('th', { scope: 'row', text: `${i + 1} (${s.index + 1})` }),
            h('td', { text: below90(s.wrong.angleDeg, s.wrongDigits) }),
            h('td', { text: angle(s.right.angleDeg, 2) }),
            h('td', { text: cosine(s.wrong.dot) }),
            h('td', { text: cosine(s.right.dot) }),
          ),
        ),
      );
      setText(past90, t(d.claims.wrongVsRight === 'under90' ? 'normals.neverPast90' : 'normals.exactly90'));

      // ---- the derivation with sample 1
      const s = d.samples[0];
      const Nname = singular ? 'C' : 'N';
      if (s) {
        setText(derivationNotes[0]!, t('normals.step1'));
        derivationSteps[0]!.set(
          `\\begin{aligned}n &= ${texTuple(s.n)}\\\\ t &= ${texTuple(s.t)}\\\\ n\\cdot t &= ${texZero(vec3.dot(s.n, s.t))}\\end{aligned}`,
        );
        setText(derivationNotes[1]!, t('normals.step2'));
        derivationSteps[1]!.set(
          `\\begin{aligned}t' &= M\\,t = ${texTuple(s.tPrime, 3, 'scientific')}\\\\ n' \\cdot t' &= 0\\ \\Rightarrow\\ (N n)${T}(M t) = 0\\end{aligned}`,
        );
        setText(derivationNotes[2]!, t('normals.step3'));
        derivationSteps[2]!.set(
          `\\begin{aligned}(${Nname}\\,n)${T}(M\\,t) &= n${T}(${Nname}${T}M)\\,t\\\\ &= ${texZero(vec3.dot(s.n, mat3.transformVector(d.NtM, s.t)))}\\end{aligned}`,
        );
      }
      setText(derivationNotes[3]!, t(singular ? 'normals.step4Singular' : 'normals.step4'));
      derivationSteps[3]!.set(
        singular
          ? `\\begin{gathered}C = \\det(M)\\,(M^{-1})${T} = ${tex(d.C)}\\\\ C${T}M = \\det(M)\\,I = ${tex(d.NtM)}\\end{gathered}`
          : `\\begin{gathered}N${T}M = \\mathrm{Id}\\ \\Rightarrow\\ N = (M^{-1})${T} = ${tex(d.N!)}\\\\ N${T}M = ${tex(d.NtM)}\\end{gathered}`,
      );
      wrongFormula.set(
        s
          ? `\\begin{gathered}M${T}M = ${tex(d.MtM)}\\\\ (M n)${T}(M t) = n${T}(M${T}M)\\,t = ${texNumber(vec3.dot(s.n, mat3.transformVector(d.MtM, s.t)), lang, 4, s.wrongPerpendicular ? 'zero' : 'scientific')}\\end{gathered}`
          : `M${T}M = ${tex(d.MtM)}`,
      );
      const s4 = d.uniformScale === null ? '' : formatMagnitude(d.uniformScale, lang, 4);
      setText(
        wrongNote,
        d.claims.wrongNote === 'similar'
          ? t('normals.wrongNoteSimilar', { s: s4 })
          : d.claims.wrongNote === 'normalHere'
            ? t('normals.wrongNoteHere')
            : t('normals.wrongNote'),
      );

      // ---- the special cases
      setText(
        caseHere,
        t(CASE_TEXT[d.claims.caseHere], {
          diff: d.nMinusM === null ? '' : formatMagnitude(d.nMinusM, lang, 2),
          s: s4,
          angle: maxError,
        }),
      );
      setText(caseRotation, t('normals.caseRotation'));
      setText(caseUniform, t('normals.caseUniform'));
      setText(caseTranslation, t('normals.caseTranslation', { offset: tuple(d.layout.offset, 3) }));

      // ---- code
      if (d.model4NormalT && s && d.w !== null) {
        const last = mat4.toRows(d.model4NormalT)[3]!;
        setText(wNote, t('normals.wNote', { offset: tuple(d.layout.offset, 3), row: tuple(last, 3), w: fmt(d.w, 4) }));
      } else setText(wNote, t('normals.wNoteSingular'));
      uniformCode.set(uniformSnippet(d, lang));
      threeCode.set(threeSnippet(d, lang));

      // ---- det < 0, singular
      setText(
        mirrorState,
        d.kind === 'mirror'
          ? t('normals.mirrorNow', { det })
          : singular
            ? t('normals.mirrorSingular')
            : t('normals.mirrorNot', { det }),
      );
      setText(mirrorSeen, d.kind === 'mirror' ? t(state.flip ? 'normals.mirrorFixed' : 'normals.mirrorUnfixed') : '');
      setText(
        singularText,
        d.claims.flattened === 'plane'
          ? t('normals.singularNow', { plane: tuple(d.plane!, 4) })
          : d.claims.flattened === 'lineOrPoint'
            ? t('normals.singularRank1')
            : t('normals.singularNot'),
      );
      singularFormula.set(
        singular
          ? `\\begin{gathered}M = ${tex(d.M)}\\quad C = ${tex(d.C)}\\\\ M${T}C = \\det(M)\\,I = 0\\end{gathered}`
          : `\\begin{gathered}C = \\det(M)\\,(M^{-1})${T} = ${texNumber(d.det, lang, 4, 'scientific')}\\,N\\\\ C = ${tex(d.C)}\\end{gathered}`,
      );
    },
  };
}
