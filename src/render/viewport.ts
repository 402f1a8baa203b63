/**
 * A three.js view that draws only when asked (an idle page draws nothing): sized by a
 * ResizeObserver, devicePixelRatio capped at 2, OrbitControls with a reset, labels in a CSS2D
 * layer, context loss handled, and without WebGL a message while the numbers keep working.
 */
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { CSS2DRenderer } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { h, setText } from '../ui/dom';
import type { Translate } from '../i18n';

export interface Viewport {
  readonly el: HTMLElement;
  readonly scene: THREE.Scene;
  readonly webgl: boolean;
  requestRender(): void;
  describe(description: string): void;
}

const HOME = new THREE.Vector3(3.2, 2.4, 4.2);

function createRenderer(): THREE.WebGLRenderer | null {
  try {
    const probe = document.createElement('canvas');
    if (!probe.getContext('webgl2') && !probe.getContext('webgl')) return null;
    return new THREE.WebGLRenderer({ antialias: true, alpha: true, preserveDrawingBuffer: true });
  } catch {
    return null;
  }
}

export function createViewport(t: Translate): Viewport {
  const el = h('div', { class: 'viewport' });
  const scene = new THREE.Scene();
  const renderer = createRenderer();
  const describeText = h('p', { class: 'sr-only', hidden: true });
  if (!renderer) {
    el.append(h('p', { class: 'fallback', role: 'status', text: t('viewport.noWebgl') }));
    return { el, scene, webgl: false, requestRender: () => undefined, describe: () => undefined };
  }
  const camera = new THREE.PerspectiveCamera(40, 4 / 3, 0.1, 100);
  camera.position.copy(HOME);
  const labels = new CSS2DRenderer();
  labels.domElement.style.position = 'absolute';
  labels.domElement.style.inset = '0';
  labels.domElement.style.pointerEvents = 'none';
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  const canvas = renderer.domElement;
  canvas.setAttribute('role', 'img');
  const lost = h('p', { class: 'fallback', role: 'status', hidden: true, text: t('viewport.contextLost') });
  const reset = h('button', { type: 'button', class: 'quiet reset', text: t('viewport.reset') });
  el.append(canvas, labels.domElement, lost, reset, describeText);

  scene.add(new THREE.HemisphereLight(0xffffff, 0xb8bcc4, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(4, 6, 5);
  scene.add(sun);

  const controls = new OrbitControls(camera, canvas);
  controls.enablePan = false;
  controls.minDistance = 2.5;
  controls.maxDistance = 14;

  let pending = false;
  let drawn = false;
  const draw = () => {
    pending = false;
    renderer.render(scene, camera);
    labels.render(scene, camera);
    if (!drawn) performance.mark('first-frame'); // read by `npm run bench`
    drawn = true;
  };
  const requestRender = () => {
    if (pending) return;
    pending = true;
    requestAnimationFrame(draw);
  };
  controls.addEventListener('change', requestRender);
  reset.addEventListener('click', () => {
    camera.position.copy(HOME);
    controls.target.set(0, 0, 0);
    controls.update();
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
    const { width, height } = el.getBoundingClientRect();
    if (width < 1 || height < 1) return;
    renderer.setSize(width, height, false);
    labels.setSize(width, height);
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
    draw();
  }).observe(el);

  return {
    el, scene, webgl: true, requestRender,
    describe(description) {
      const label = t('viewport.label', { description });
      if (canvas.getAttribute('aria-label') !== label) canvas.setAttribute('aria-label', label);
      setText(describeText, label);
    },
  };
}
