/**
 * Two renders of one mesh side by side in one scene, same camera, same light: its normals transformed by
 * M (left, wrong) and by N = (M⁻¹)ᵀ (right). Both are shaded by our own shader from the normal matrix
 * src/math computes (never three.js's), so the wrong one is really drawn wrong. Arrows n′ and t′ = M t at
 * a few vertices, the largest error marked, each render named.
 */
import * as THREE from 'three';
import type { Viewport } from '../../render/viewport';
import { label, marker, vectorArrow, type VectorArrow } from '../../render/objects';
import { meshGeometry, type MeshId } from '../../render/meshes';
import { mat4ToThree } from '../../interop/three';
import { setText } from '../../ui/dom';
import { METHOD_COLOURS } from '../../ui/palette';
import type { Translate } from '../../i18n';
import { mat3, mat4, vec3, type Mat4, type Vec3 } from '../../math';
import { SAMPLE_COUNT, SCREEN_UP, glslMat3, type Derived, type State } from './state';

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

const hex = (colour: string) => new THREE.Color(colour).getHex();

type Which = 'wrong' | 'right';

interface Lane {
  readonly which: Which;
  readonly material: THREE.ShaderMaterial;
  readonly mesh: THREE.Mesh;
  readonly arrows: THREE.Group;
  readonly normals: readonly VectorArrow[];
  readonly tangents: readonly VectorArrow[];
  readonly worst: THREE.Object3D;
  readonly name: ReturnType<typeof label>;
}

/** One render: the mesh with its shader, its arrows, the largest error's marker, its name; added to the scene. */
function createLane(viewport: Viewport, which: Which): Lane {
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
}

/** A lane moved by `shift` along the screen's right: its model and normal matrices, arrows, marker and name. */
function placeLane(lane: Lane, d: Derived, shift: Vec3, t: Translate): void {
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
  lane.name.position.set(...vec3.add(shift, vec3.scale(SCREEN_UP, d.layout.halfHeight + ARROW_LENGTH + 0.3)));
  const singular = d.kind === 'singular';
  setText(
    lane.name.element,
    t(lane.which === 'wrong' ? 'normals.viewByM' : singular ? 'normals.viewByC' : 'normals.viewByN'),
  );
}

/**
 * Both meshes whole in the home view, tightly: their own drawn points (not their boxes' corners, which
 * project wider) and the arrows' tips, so the two renders fill the view (a phone, a compact embed).
 */
function frameBoth(viewport: Viewport, d: Derived): void {
  const stride = Math.max(1, Math.floor(d.mesh.positions.length / 600));
  const corners: [number, number, number][] = [];
  for (const sign of [-1, 1]) {
    const shift = vec3.scale(d.layout.offset, sign);
    for (let i = 0; i < d.mesh.positions.length; i += stride)
      corners.push(
        vec3.add(shift, mat3.transformVector(d.drawn, d.mesh.positions[i]!)) as unknown as [number, number, number],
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

/** The two lanes, left (by M) and right (by N), along the home view's right; their update sets the scene. */
export function createRenders(viewport: Viewport, t: Translate): { update(state: State, d: Derived): void } {
  const geometries = new Map<MeshId, THREE.BufferGeometry>();
  const geometryOf = (d: Derived) => {
    let g = geometries.get(d.mesh.id);
    if (!g) geometries.set(d.mesh.id, (g = meshGeometry(d.mesh)));
    return g;
  };
  const lanes = (['wrong', 'right'] as const).map((which) => createLane(viewport, which));
  let shownGeometry: MeshId | null = null;
  let shownMatrices: Derived | null = null;
  return {
    update(state, d) {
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
        lane.arrows.visible = state.arrows;
      }
      // the matrices, only when they changed
      if (shownMatrices !== d) {
        shownMatrices = d;
        lanes.forEach((lane, li) => placeLane(lane, d, vec3.scale(d.layout.offset, li === 0 ? -1 : 1), t));
        frameBoth(viewport, d);
      }
      viewport.requestRender();
    },
  };
}
