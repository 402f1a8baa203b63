/**
 * A three.js view that draws only when asked (an idle page draws nothing): sized by a
 * ResizeObserver, devicePixelRatio capped at 2, OrbitControls with a reset, labels in a CSS2D
 * layer, context loss handled, and without WebGL a message while the numbers keep working.
 */
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { CSS2DRenderer } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { h } from '../ui/dom';
import type { Translate } from '../i18n';

export interface Viewport {
  readonly el: HTMLElement;
  readonly scene: THREE.Scene;
  readonly webgl: boolean;
  requestRender(): void;
  describe(description: string): void;
}

const HOME_DIRECTION = new THREE.Vector3(3.2, 2.4, 4.2).normalize();
const FOV_DEG = 40;

/** The distance at which a sphere of `radius` fills the narrower of the two fields of view. */
export function homeDistance(radius: number, aspect: number): number {
  const halfV = (FOV_DEG * Math.PI) / 360;
  const halfH = Math.atan(Math.tan(halfV) * aspect);
  return radius / Math.sin(Math.min(halfV, halfH));
}

/** One WebGL2 context, made here so that its absence is a message, not a console error from three.js. */
function createRenderer(): THREE.WebGLRenderer | null {
  try {
    const canvas = document.createElement('canvas');
    const context = canvas.getContext('webgl2', { antialias: true, alpha: true });
    return context ? new THREE.WebGLRenderer({ canvas, context }) : null;
  } catch {
    return null;
  }
}

/** `radius`: the part of the scene that the home view keeps in view, whatever the shape of the view. */
export function createViewport(t: Translate, radius = 2): Viewport {
  const el = h('div', { class: 'viewport' });
  const scene = new THREE.Scene();
  const renderer = createRenderer();
  if (!renderer) {
    el.append(h('p', { class: 'fallback', role: 'status', text: t('viewport.noWebgl') }));
    return { el, scene, webgl: false, requestRender: () => undefined, describe: () => undefined };
  }
  const camera = new THREE.PerspectiveCamera(FOV_DEG, 4 / 3, 0.1, 100);
  let atHome = true; // until the reader turns the view: then a resize keeps their view
  const goHome = () => {
    camera.position.copy(HOME_DIRECTION).multiplyScalar(homeDistance(radius, camera.aspect));
    controls.target.set(0, 0, 0);
    controls.update();
    atHome = true;
  };
  const labels = new CSS2DRenderer();
  labels.domElement.style.position = 'absolute';
  labels.domElement.style.inset = '0';
  labels.domElement.style.pointerEvents = 'none';
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  const canvas = renderer.domElement;
  canvas.setAttribute('role', 'img');
  const lost = h('p', { class: 'fallback', role: 'status', hidden: true, text: t('viewport.contextLost') });
  const reset = h('button', { type: 'button', class: 'quiet reset', text: t('viewport.reset') });
  el.append(canvas, labels.domElement, lost, reset);

  scene.add(new THREE.HemisphereLight(0xffffff, 0xb8bcc4, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(4, 6, 5);
  scene.add(sun);

  const controls = new OrbitControls(camera, canvas);
  controls.enablePan = false;
  controls.minDistance = 2.5;
  controls.maxDistance = 20;
  controls.addEventListener('start', () => void (atHome = false));
  goHome();

  let pending = false;
  let drawn = false;
  let size = { width: 0, height: 0 };
  const draw = () => {
    pending = false;
    renderer.render(scene, camera);
    labels.render(scene, camera);
    if (!drawn) performance.mark('first-frame'); // read by `npm run bench`
    drawn = true;
  };
  /** Fits the drawing buffer to the container; false when it has no size or the same one. */
  const fit = () => {
    const width = el.clientWidth;
    const height = el.clientHeight;
    if (width < 1 || height < 1 || (width === size.width && height === size.height)) return false;
    size = { width, height };
    renderer.setSize(width, height, false);
    labels.setSize(width, height);
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
    if (atHome) goHome();
    return true;
  };
  const requestRender = () => {
    if (pending) return;
    pending = true;
    if (drawn) requestAnimationFrame(() => { if (pending) draw(); }); // a resize may have drawn it meanwhile
    // The first frame is drawn as soon as the page has built itself (not a vsync later), at its real
    // size; a container without a size yet is drawn by the ResizeObserver once it has one.
    else queueMicrotask(() => { if (fit() || size.width > 0) draw(); });
  };
  controls.addEventListener('change', requestRender);
  reset.addEventListener('click', () => {
    goHome();
    requestRender();
  });
  canvas.addEventListener('webglcontextlost', (e) => {
    e.preventDefault();
    lost.hidden = false;
  });
  canvas.addEventListener('webglcontextrestored', () => {
    lost.hidden = true;
    requestRender();
  });
  new ResizeObserver(() => {
    if (fit()) draw();
  }).observe(el);

  return {
    el, scene, webgl: true, requestRender,
    describe(description) {
      const label = t('viewport.label', { description });
      if (canvas.getAttribute('aria-label') !== label) canvas.setAttribute('aria-label', label);
    },
  };
}
