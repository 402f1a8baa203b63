/**
 * A three.js view that draws only when asked (an idle page draws nothing): sized by a
 * ResizeObserver, devicePixelRatio capped at 2, OrbitControls with a reset, labels in a CSS2D
 * layer, context loss handled, and without WebGL a message while the numbers keep working.
 */
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { CSS2DObject, CSS2DRenderer } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { h } from '../dom';
import { registerFigureView } from './figure-views';
import {
  DARK_SLIDE_FILTER,
  drawLabels,
  exportFovDeg,
  labelBoxes,
  labelScale,
  labelStyle,
  ndcToImage,
  type FigureBackground,
  type FigureLabel,
  wrappedLines,
} from './figure';
import { placeLabels, tipBox, TIP_HALF_PX, type Box } from './label-placement';
import { ArrowTip } from './objects';
import type { Translate } from '../i18n';

export interface Viewport {
  readonly el: HTMLElement;
  readonly scene: THREE.Scene;
  /** The camera that draws the scene (null without WebGL): for pages that pick points under the pointer. */
  readonly camera: THREE.PerspectiveCamera | null;
  readonly webgl: boolean;
  requestRender(): void;
  describe(description: string): void;
  /**
   * Points (world) that the home view keeps in view besides the labels: a scene wider than its radius
   * (objects side by side) stays whole on a narrow screen. Goes home again when the view is there.
   */
  frame(points: readonly (readonly [number, number, number])[]): void;
  /**
   * Drags on the view that are the page's, not the orbit's (a handle, the object itself); the first handler that grabs
   * wins.
   */
  onDrag(handler: DragHandler): void;
  /**
   * A second view of the same scene through the page's camera, in a corner of the same canvas, drawn with the main one.
   */
  inset(o: InsetOptions): Inset;
  /**
   * The view drawn at `width` × `height` (pixel ratio 1) into a 2D canvas, with its insets and labels,
   * framed as on screen (same camera; a narrower image widens the field so what was seen stays):
   * one frame, read back in the same task, then the view is drawn again at its own size. `dark`: transparent, its
   * lines and labels made light, for a dark slide.
   */
  figure(width: number, height: number, background: FigureBackground): HTMLCanvasElement;
}

/** Where the pointer is on the view. */
export interface PointerAt {
  /** CSS pixels from the canvas's top-left corner. */
  readonly px: readonly [number, number];
  /** The canvas's size in CSS pixels. */
  readonly size: readonly [number, number];
  /** The main view's normalized device coordinates, [−1, 1]², y up. */
  readonly ndc: readonly [number, number];
}

export interface DragHandler {
  /**
   * A press (mouse, pen or touch; the primary button): true takes this drag, so the view does not orbit and the pointer
   * is captured.
   */
  grab(at: PointerAt): boolean;
  move(at: PointerAt): void;
  release?(): void;
  /** While no button is pressed: true shows a grab cursor. */
  hover?(at: PointerAt): boolean;
}

export interface InsetOptions {
  /**
   * The page's camera: its matrices are the page's (e.g. from src/math's View); the viewport sets its aspect to the
   * inset's.
   */
  readonly camera: THREE.PerspectiveCamera;
  /**
   * The inset's frame in CSS pixels from the canvas's top-left, for a canvas of this size. Its top `caption` pixels
   * hold its caption (measured at the frame's width, a wrapped one included): the scene is drawn below them, so the
   * caption never covers it; a page that wants a drawing of some shape adds `caption` to its height.
   */
  place(width: number, height: number, caption: number): { x: number; y: number; width: number; height: number };
  /** Its caption, on its corner (and for screen readers, in the view's description). */
  readonly label: string;
}

export interface Inset {
  rect(): { x: number; y: number; width: number; height: number };
  contains(at: PointerAt): boolean;
}

/**
 * Layers of objects seen in one view only (object.layers.set(…)): the main view's camera draws layers 0 and 1, an
 * inset's 0 and 2.
 */
export const LAYER_MAIN_ONLY = 1;
export const LAYER_INSET_ONLY = 2;
const NO_INSET: Inset = { rect: () => ({ x: 0, y: 0, width: 0, height: 0 }), contains: () => false };

/** Where the home view looks from: pages that lay out objects for it (side by side on screen) read it. */
export const HOME_DIRECTION: Readonly<THREE.Vector3> = new THREE.Vector3(3.2, 2.4, 4.2).normalize();
/** The home view's right and up (world): objects laid out along them sit side by side on screen (lanes, a grid). */
export function homeScreenBasis(): { right: THREE.Vector3; up: THREE.Vector3 } {
  const back = HOME_DIRECTION.clone();
  const right = new THREE.Vector3(0, 1, 0).cross(back).normalize();
  return { right, up: back.clone().cross(right) };
}
const FOV_DEG = 40;
/** Between an inset's caption and the scene drawn under it. */
const CAPTION_GAP_PX = 3;
const LABEL_MARGIN_PX = 22; // half a label's width or height, and a little air

/** The distance at which a sphere of `radius` fills the narrower of the two fields of view. */
export function homeDistance(radius: number, aspect: number): number {
  const halfV = (FOV_DEG * Math.PI) / 360;
  const halfH = Math.atan(Math.tan(halfV) * aspect);
  return radius / Math.sin(Math.min(halfV, halfH));
}

/**
 * The distance along `direction` (unit, towards the camera, which looks at the origin with world y
 * up) at which every point projects inside the view, `marginPx` from its edges: a label is a point
 * with a size on screen, so the margin is in pixels. Never nearer than `homeDistance(radius)`.
 */
export function fitDistance(
  points: readonly (readonly [number, number, number])[],
  radius: number,
  direction: readonly [number, number, number],
  widthPx: number,
  heightPx: number,
  marginPx: number,
): number {
  const aspect = widthPx / heightPx;
  const tanV = Math.tan((FOV_DEG * Math.PI) / 360);
  const tanH = tanV * aspect;
  const usableV = tanV * Math.max(0.2, 1 - (2 * marginPx) / heightPx);
  const usableH = tanH * Math.max(0.2, 1 - (2 * marginPx) / widthPx);
  // the camera's frame: back = direction, right = up × back, up' = back × right
  const [bx, by, bz] = direction;
  const rl = Math.hypot(bz, bx);
  const right = [bz / rl, 0, -bx / rl];
  const up = [by * right[2]! - bz * right[1]!, bz * right[0]! - bx * right[2]!, bx * right[1]! - by * right[0]!];
  let distance = homeDistance(radius, aspect);
  for (const p of points) {
    const depth = p[0] * bx + p[1] * by + p[2] * bz; // towards the camera
    const x = Math.abs(p[0] * right[0]! + p[2] * right[2]!);
    const y = Math.abs(p[0] * up[0]! + p[1] * up[1]! + p[2] * up[2]!);
    distance = Math.max(distance, depth + x / usableH, depth + y / usableV);
  }
  return distance;
}

const ORBIT_STEP_RAD = (5 * Math.PI) / 180;
const ZOOM_STEP = 1.1;

/** A renderer in software (SwiftShader, llvmpipe, WARP): a lecture-hall PC without a usable GPU, or a VM. */
export function isSoftwareRenderer(name: string): boolean {
  return /SwiftShader|llvmpipe|softpipe|Software Rasterizer|Microsoft Basic Render|\bWARP\b/i.test(name);
}

function rendererName(gl: WebGL2RenderingContext): string {
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  return String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER) ?? '');
}

/**
 * One WebGL2 context, made here so that its absence is a message, not a console error from three.js.
 * Multisampled, except on a software renderer: there antialiasing halves the frames of Play (measured
 * in `npm run bench`), and smooth motion matters more than smooth edges.
 */
function createRenderer(): THREE.WebGLRenderer | null {
  try {
    let canvas = document.createElement('canvas');
    let context = canvas.getContext('webgl2', { antialias: true, alpha: true });
    if (context && isSoftwareRenderer(rendererName(context))) {
      context.getExtension('WEBGL_lose_context')?.loseContext();
      canvas = document.createElement('canvas');
      context = canvas.getContext('webgl2', { antialias: false, alpha: true });
    }
    return context ? new THREE.WebGLRenderer({ canvas, context }) : null;
  } catch {
    return null;
  }
}

type Rect = { x: number; y: number; width: number; height: number };
type Point = readonly [number, number, number];

/** An inset as the viewport holds it: its options, its frame on screen, its rectangle now. */
interface InsetEntry {
  readonly o: InsetOptions;
  readonly frame: HTMLElement;
  rect: Rect;
  /** The caption's band at the frame's top, in CSS pixels on screen. */
  caption: number;
}

/** An inset's frame and the caption's band at its top, on screen or in a figure. */
type InsetPlace = { readonly frame: Rect; readonly caption: number };

/** Where an inset's scene is drawn: its frame below the caption's band. */
function drawingOf({ frame, caption }: InsetPlace): Rect {
  return { x: frame.x, y: frame.y + caption, width: frame.width, height: Math.max(0, frame.height - caption) };
}

/** What the viewport's parts share: its three.js objects, its elements, and where it is now. */
interface Core {
  readonly t: Translate;
  readonly radius: number;
  readonly el: HTMLElement;
  readonly scene: THREE.Scene;
  readonly renderer: THREE.WebGLRenderer;
  readonly canvas: HTMLCanvasElement;
  readonly camera: THREE.PerspectiveCamera;
  readonly labels: CSS2DRenderer;
  readonly controls: OrbitControls;
  readonly reset: HTMLElement;
  readonly insets: InsetEntry[];
  /** Until the reader turns the view: then a resize keeps their view. */
  atHome: boolean;
  /** The drawing buffer's, in CSS pixels. */
  size: { width: number; height: number };
  /** The points the page asked the home view to frame. */
  framed: readonly Point[];
}

/** Without WebGL: a message, and a viewport that does nothing (the page's numbers keep working). */
function withoutWebgl(t: Translate, el: HTMLElement, scene: THREE.Scene): Viewport {
  el.append(h('p', { class: 'fallback', role: 'status', text: t('viewport.noWebgl') }));
  registerFigureView({ el, render: null });
  const figure = () => {
    throw new Error('no WebGL');
  };
  return {
    el,
    scene,
    camera: null,
    webgl: false,
    requestRender: () => undefined,
    describe: () => undefined,
    frame: () => undefined,
    onDrag: () => undefined,
    inset: () => NO_INSET,
    figure,
  };
}

/** The canvas (focusable, an image to screen readers), the labels' layer, the context-lost message, the reset. */
function createCore(t: Translate, radius: number, el: HTMLElement, scene: THREE.Scene, renderer: THREE.WebGLRenderer) {
  const camera = new THREE.PerspectiveCamera(FOV_DEG, 4 / 3, 0.1, 100);
  camera.layers.enable(LAYER_MAIN_ONLY);
  const labels = new CSS2DRenderer();
  labels.domElement.style.position = 'absolute';
  labels.domElement.style.inset = '0';
  labels.domElement.style.pointerEvents = 'none';
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  const canvas = renderer.domElement;
  canvas.setAttribute('role', 'img');
  canvas.tabIndex = 0; // turned by keyboard too: arrows orbit, + and − zoom, Home resets
  const lost = h('p', { class: 'fallback', role: 'status', hidden: true, text: t('viewport.contextLost') });
  const reset = h('button', { type: 'button', class: 'quiet reset', text: t('viewport.reset') });
  el.append(canvas, labels.domElement, lost, reset);
  addLights(scene);
  const controls = new OrbitControls(camera, canvas);
  controls.enablePan = false;
  controls.minDistance = 2.5;
  controls.maxDistance = 20;
  const where = { atHome: true, size: { width: 0, height: 0 }, framed: [], insets: [] };
  const core: Core = { t, radius, el, scene, renderer, canvas, camera, labels, controls, reset, ...where };
  controls.addEventListener('start', () => void (core.atHome = false));
  goHome(core);
  return { core, lost };
}

function addLights(scene: THREE.Scene): void {
  scene.add(new THREE.HemisphereLight(0xffffff, 0xb8bcc4, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(4, 6, 5);
  scene.add(sun);
}

/**
 * Every label where it is now, and the points the page asked for: the home view frames them all, not only the scene's
 * radius.
 */
function framedPoints(core: Core): Point[] {
  const points: Point[] = [...core.framed];
  const at = new THREE.Vector3();
  core.scene.updateMatrixWorld();
  core.scene.traverseVisible((o) => {
    if (o instanceof CSS2DObject) points.push(o.getWorldPosition(at).toArray());
  });
  return points;
}

function goHome(core: Core): void {
  const { size, camera, controls } = core;
  const distance =
    size.width > 0
      ? fitDistance(framedPoints(core), core.radius, HOME_DIRECTION.toArray(), size.width, size.height, LABEL_MARGIN_PX)
      : homeDistance(core.radius, camera.aspect);
  camera.position.copy(HOME_DIRECTION).multiplyScalar(distance);
  controls.target.set(0, 0, 0);
  controls.update();
  core.atHome = true;
}

/**
 * Each inset's rectangle, frame and camera for the view's size now. The caption's band is measured in a frame of the
 * inset's width (placed once without it), so a caption that wraps gets its two lines. The frame says where its scene is
 * drawn (data-drawing: x,y,width,height in the view's pixels) for the layout tests.
 */
function placeInsets(core: Core): void {
  const { width: viewWidth, height: viewHeight } = core.size;
  for (const inset of core.insets) {
    inset.frame.style.width = `${inset.o.place(viewWidth, viewHeight, 0).width}px`;
    const caption = inset.frame.firstElementChild as HTMLElement;
    inset.caption = Math.ceil(caption.offsetTop + caption.offsetHeight + CAPTION_GAP_PX);
    inset.rect = inset.o.place(viewWidth, viewHeight, inset.caption);
    const { x, y, width, height } = inset.rect;
    Object.assign(inset.frame.style, { left: `${x}px`, top: `${y}px`, width: `${width}px`, height: `${height}px` });
    const drawing = drawingOf({ frame: inset.rect, caption: inset.caption });
    inset.frame.dataset.drawing = [drawing.x, drawing.y, drawing.width, drawing.height].join(',');
    inset.o.camera.aspect = drawing.width / Math.max(1, drawing.height);
    inset.o.camera.updateProjectionMatrix();
  }
}

/**
 * Each inset in its place in a drawing buffer `height` CSS pixels high (the view's, or a figure's): its whole frame
 * cleared (the caption's band hides the main view behind it too), its scene under the band.
 */
function drawInsets(core: Core, places: readonly InsetPlace[], width: number, height: number): void {
  const { renderer } = core;
  const scissor = (r: Rect) => {
    const bottom = height - r.y - r.height; // three.js counts from the bottom
    renderer.setViewport(r.x, bottom, r.width, r.height);
    renderer.setScissor(r.x, bottom, r.width, r.height);
  };
  core.insets.forEach(({ o }, i) => {
    const place = places[i]!;
    const drawing = drawingOf(place);
    if (drawing.width < 1 || drawing.height < 1) return;
    renderer.setScissorTest(true);
    renderer.setClearColor(0xf7f8fa, 1);
    scissor(place.frame);
    renderer.clear();
    scissor(drawing);
    renderer.render(core.scene, o.camera);
  });
  if (core.insets.length === 0) return;
  renderer.setScissorTest(false);
  renderer.setClearColor(0x000000, 0);
  renderer.setViewport(0, 0, width, height);
}

/** Fits the drawing buffer to the container; false when it has no size or the same one. */
function fit(core: Core): boolean {
  const width = core.el.clientWidth;
  const height = core.el.clientHeight;
  if (width < 1 || height < 1 || (width === core.size.width && height === core.size.height)) return false;
  core.size = { width, height };
  core.renderer.setSize(width, height, false);
  core.labels.setSize(width, height);
  core.camera.aspect = width / height;
  core.camera.updateProjectionMatrix();
  placeInsets(core);
  forgetMeasuredBoxes(); // a narrow window's styles may size the labels otherwise
  if (core.atHome) goHome(core);
  return true;
}

/**
 * Drawing only when asked: `draw` now, `requestRender` once before the next frame. A view out of the window (a card's
 * own view below, a slide of a deck not shown, a card hidden) is not drawn: asked meanwhile, it is drawn when it comes
 * into sight. On a software renderer a frame of a second view costs as much as the stage's: Play went at half speed.
 */
function drawing(core: Core): { draw: () => void; requestRender: () => void } {
  let pending = false;
  let drawn = false;
  let inSight = true; // until the observer's first report: the first frame never waits for it
  let missed = false;
  if (typeof IntersectionObserver === 'function')
    new IntersectionObserver(([entry]) => {
      inSight = entry!.isIntersecting;
      if (inSight && missed) {
        missed = false;
        requestRender();
      }
    }).observe(core.renderer.domElement);
  // paper shows every view as the state is: what was skipped out of sight is drawn before a print
  window.addEventListener('beforeprint', () => {
    if (!missed) return;
    missed = false;
    draw();
  });
  const draw = () => {
    pending = false;
    core.renderer.render(core.scene, core.camera);
    drawInsets(
      core,
      core.insets.map((inset) => ({ frame: inset.rect, caption: inset.caption })),
      core.size.width,
      core.size.height,
    );
    measureLabels(core); // before CSS2DRenderer writes their transforms: one layout read, not one after the writes
    core.labels.render(core.scene, core.camera);
    placeScreenLabels(core);
    if (!drawn) performance.mark('first-frame'); // read by `npm run bench`
    drawn = true;
  };
  const requestRender = () => {
    if (pending) return;
    pending = true;
    if (drawn)
      requestAnimationFrame(() => {
        if (!pending) return; // a resize may have drawn it meanwhile
        if (inSight) return draw();
        pending = false;
        missed = true;
      });
    // The first frame is drawn as soon as the page has built itself (not a vsync later), at its real
    // size; a container without a size yet is drawn by the ResizeObserver once it has one.
    else
      queueMicrotask(() => {
        if (fit(core) || core.size.width > 0) draw();
      });
  };
  return { draw, requestRender };
}

/** A key's step applied to `spherical` (arrows orbit, + and − zoom); false for a key that is not the view's. */
function keyStep(e: KeyboardEvent, spherical: THREE.Spherical): boolean {
  const step = e.shiftKey ? ORBIT_STEP_RAD / 5 : ORBIT_STEP_RAD;
  switch (e.key) {
    case 'ArrowLeft':
      spherical.theta -= step;
      return true;
    case 'ArrowRight':
      spherical.theta += step;
      return true;
    case 'ArrowUp':
      spherical.phi -= step;
      return true;
    case 'ArrowDown':
      spherical.phi += step;
      return true;
    case '+':
    case '=':
      spherical.radius /= ZOOM_STEP;
      return true;
    case '-':
    case '−':
    case '_':
      spherical.radius *= ZOOM_STEP;
      return true;
    default:
      return false;
  }
}

/** The keyboard turns the view: arrows orbit (Shift: finer), + and − zoom, Home goes home. */
function keyboardOrbit(core: Core, requestRender: () => void): void {
  const { camera, controls } = core;
  core.canvas.addEventListener('keydown', (e) => {
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    if (e.key === 'Home') {
      e.preventDefault();
      goHome(core);
      requestRender();
      return;
    }
    const spherical = new THREE.Spherical().setFromVector3(camera.position.clone().sub(controls.target));
    if (!keyStep(e, spherical)) return;
    e.preventDefault();
    spherical.phi = Math.min(Math.PI - 1e-3, Math.max(1e-3, spherical.phi));
    spherical.radius = Math.min(controls.maxDistance, Math.max(controls.minDistance, spherical.radius));
    camera.position.copy(controls.target).add(new THREE.Vector3().setFromSpherical(spherical));
    core.atHome = false;
    controls.update();
    requestRender();
  });
}

/** The reset button, context loss and restoring, and the container's resizes. */
function viewEvents(core: Core, lost: HTMLElement, view: { draw: () => void; requestRender: () => void }): void {
  core.reset.addEventListener('click', () => {
    goHome(core);
    view.requestRender();
  });
  core.canvas.addEventListener('webglcontextlost', (e) => {
    e.preventDefault();
    lost.hidden = false;
  });
  core.canvas.addEventListener('webglcontextrestored', () => {
    lost.hidden = true;
    view.requestRender();
  });
  new ResizeObserver(() => {
    if (fit(core)) view.draw();
  }).observe(core.el);
}

/** The page's drags, in the capture phase: a press that a handler takes never reaches the orbit controls. */
function pageDrags(core: Core): DragHandler[] {
  const { canvas, el } = core;
  const handlers: DragHandler[] = [];
  let dragging: DragHandler | null = null;
  const pointerAt = (e: PointerEvent): PointerAt => {
    const r = canvas.getBoundingClientRect();
    const x = e.clientX - r.left,
      y = e.clientY - r.top;
    return { px: [x, y], size: [r.width, r.height], ndc: [(x / r.width) * 2 - 1, 1 - (y / r.height) * 2] };
  };
  const press = (e: PointerEvent) => {
    if (e.button !== 0 || dragging) return;
    const at = pointerAt(e);
    dragging = handlers.find((handler) => handler.grab(at)) ?? null;
    if (!dragging) return;
    e.stopImmediatePropagation();
    e.preventDefault();
    canvas.setPointerCapture(e.pointerId);
    canvas.focus({ preventScroll: true });
    el.style.cursor = 'grabbing';
  };
  const move = (e: PointerEvent) => {
    if (dragging) {
      e.stopImmediatePropagation();
      dragging.move(pointerAt(e));
    } else if (e.buttons === 0 && handlers.length > 0) {
      const at = pointerAt(e);
      el.style.cursor = handlers.some((handler) => handler.hover?.(at)) ? 'grab' : '';
    }
  };
  const release = (e: PointerEvent) => {
    if (!dragging) return;
    e.stopImmediatePropagation();
    const done = dragging;
    dragging = null;
    if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
    el.style.cursor = '';
    done.release?.();
  };
  canvas.addEventListener('pointerdown', press, { capture: true });
  canvas.addEventListener('pointermove', move, { capture: true });
  canvas.addEventListener('pointerup', release, { capture: true });
  canvas.addEventListener('pointercancel', release, { capture: true });
  return handlers;
}

/**
 * The labels as the figure's camera sees them (those the view shows: visible, on its layers, in front), at image
 * pixels.
 */
function figureLabels(scene: THREE.Scene, shot: THREE.PerspectiveCamera, width: number, height: number): FigureLabel[] {
  const found: FigureLabel[] = [];
  const at = new THREE.Vector3();
  scene.updateMatrixWorld();
  scene.traverseVisible((o) => {
    if (!(o instanceof CSS2DObject) || !o.layers.test(shot.layers)) return;
    const text = o.element.textContent ?? '';
    if (text.trim() === '') return;
    o.getWorldPosition(at).project(shot);
    if (at.z < -1 || at.z > 1) return;
    found.push({
      lines: text.split('\n'),
      at: ndcToImage([at.x, at.y], width, height),
      center: [o.center.x, o.center.y],
      style: labelStyle(o.element),
    });
  });
  return found;
}

/** The scene through the shot's camera, with the insets in their places, into `g`; then the screen's view again. */
function renderFigure(
  core: Core,
  g: CanvasRenderingContext2D,
  shot: { camera: THREE.PerspectiveCamera; places: readonly InsetPlace[]; transparent: boolean },
  draw: () => void,
): void {
  const { renderer, scene, size } = core;
  const { width, height } = g.canvas;
  const { places, transparent } = shot;
  const background = scene.background;
  const pixelRatio = renderer.getPixelRatio();
  try {
    if (transparent) scene.background = null;
    renderer.setPixelRatio(1);
    renderer.setSize(width, height, false);
    renderer.setClearColor(0x000000, 0);
    renderer.render(scene, shot.camera);
    core.insets.forEach(({ o }, i) => {
      const drawing = drawingOf(places[i]!);
      o.camera.aspect = drawing.width / Math.max(1, drawing.height);
      o.camera.updateProjectionMatrix();
    });
    drawInsets(core, places, width, height);
    g.drawImage(core.canvas, 0, 0); // in the same task as the render: no preserveDrawingBuffer needed
  } finally {
    scene.background = background;
    renderer.setPixelRatio(pixelRatio);
    renderer.setSize(size.width, size.height, false);
    placeInsets(core);
    if (size.width > 0) draw(); // the screen's own frame again, before the browser shows the resized canvas
  }
}

/** Each inset's frame and caption, as on screen, scaled with it. */
function drawInsetFrames(core: Core, g: CanvasRenderingContext2D, rects: readonly Rect[]): void {
  core.insets.forEach((inset, i) => {
    const rect = rects[i]!;
    const k = rect.width / Math.max(1, inset.rect.width);
    const frameStyle = getComputedStyle(inset.frame);
    g.strokeStyle = frameStyle.borderTopColor;
    g.lineWidth = (parseFloat(frameStyle.borderTopWidth) || 2) * k;
    g.strokeRect(rect.x, rect.y, rect.width, rect.height);
    const caption = inset.frame.firstElementChild as HTMLElement;
    const at: [number, number] = [rect.x + caption.offsetLeft * k, rect.y + caption.offsetTop * k];
    const style = labelStyle(caption);
    // wrapped as on screen: one line of a caption that wraps there runs past the inset's edge
    const width = (caption.clientWidth - 2 * style.paddingPx[0]) * k;
    const lines = wrappedLines(g, inset.o.label, style, k, width);
    drawLabels(g, [{ lines, at, center: [0, 0], style }], k);
  });
}

/*
 * Issue 23 (items 5, 6, 10): the labels kept off one another, the arrows' tips, the insets and the reset button, and
 * inside the view, on screen and in a figure alike (label-placement.ts). The tips and the figure's placed boxes are
 * written on the view's element (data-arrow-tips, data-figure) for the e2e suite's geometry checks.
 */

/** The arrows' tips that `camera` sees, at pixels of a `width` × `height` image (y down). */
function arrowTips(scene: THREE.Scene, camera: THREE.Camera, width: number, height: number): [number, number][] {
  const tips: [number, number][] = [];
  const at = new THREE.Vector3();
  scene.updateMatrixWorld();
  scene.traverseVisible((o) => {
    if (!(o instanceof ArrowTip) || !o.layers.test(camera.layers)) return;
    o.getWorldPosition(at).project(camera);
    if (at.z >= -1 && at.z <= 1) tips.push(ndcToImage([at.x, at.y], width, height));
  });
  return tips;
}

/*
 * Issue 24 (item 3): the sizes of the labels, the insets' frames and the reset button read from the layout only when
 * what sizes them changed (a label's text or class, a frame's inline style), the view was resized or fonts arrived:
 * reading them every frame forced a layout in the middle of each drawn frame.
 */
let layoutGeneration = 0;
/** Forgets every box measured (the view resized, fonts arrived). */
function forgetMeasuredBoxes(): void {
  layoutGeneration++;
}
if (typeof document !== 'undefined') document.fonts?.addEventListener('loadingdone', forgetMeasuredBoxes);
const offsetBoxes = new WeakMap<HTMLElement, { key: string; box: Box }>();
const labelSizes = new WeakMap<HTMLElement, { key: string; size: readonly [number, number] }>();

/** An element's box in its offset parent (the view), or null when it is not laid out. */
function offsetBox(el: HTMLElement): Box | null {
  const key = `${layoutGeneration}|${el.style.cssText}`;
  const known = offsetBoxes.get(el);
  if (known?.key === key) return known.box;
  if (el.offsetWidth === 0) return null;
  const box = { x: el.offsetLeft, y: el.offsetTop, width: el.offsetWidth, height: el.offsetHeight };
  offsetBoxes.set(el, { key, box });
  return box;
}

/** A label's offsetWidth and offsetHeight. */
function labelSize(el: HTMLElement): readonly [number, number] {
  const key = `${layoutGeneration}|${el.className}|${el.textContent}`;
  const known = labelSizes.get(el);
  if (known?.key === key) return known.size;
  const size = [el.offsetWidth, el.offsetHeight] as const;
  // a label not laid out (its view hidden: a deck's slide out of sight) is measured again once it is shown
  if (size[0] > 0 || el.textContent === '') labelSizes.set(el, { key, size });
  return size;
}

/** Every visible label's size read (and kept), the frames' boxes too: the frame's reads, done before its writes. */
function measureLabels(core: Core): void {
  core.scene.traverseVisible((o) => {
    if (o instanceof CSS2DObject && o.layers.test(core.camera.layers)) labelSize(o.element);
  });
  for (const inset of core.insets) offsetBox(inset.frame);
  offsetBox(core.reset);
}

/** The labels CSS2DRenderer has just shown, each with its element and its box at its anchor (view pixels). */
function screenLabels(core: Core): { el: HTMLElement; box: Box }[] {
  const { width, height } = core.size;
  const found: { el: HTMLElement; box: Box }[] = [];
  const at = new THREE.Vector3();
  core.scene.traverseVisible((o) => {
    if (!(o instanceof CSS2DObject) || o.element.style.display === 'none') return;
    if (!o.layers.test(core.camera.layers)) return;
    const [w, h] = labelSize(o.element);
    if (w === 0) return;
    o.getWorldPosition(at).project(core.camera);
    const [x, y] = ndcToImage([at.x, at.y], width, height);
    found.push({ el: o.element, box: { x: x - o.center.x * w, y: y - o.center.y * h, width: w, height: h } });
  });
  return found;
}

/** After CSS2DRenderer has put each label on its anchor: each moved to its placed spot (its transform, extended). */
function placeScreenLabels(core: Core): void {
  const { width, height } = core.size;
  const tips = arrowTips(core.scene, core.camera, width, height);
  const shown = screenLabels(core);
  const frames = [...core.insets.map((inset) => offsetBox(inset.frame)), offsetBox(core.reset)];
  const obstacles = [
    ...tips.map((tip) => tipBox(tip)),
    ...frames.filter((box) => box !== null),
    ...keptOffBoxes(core.scene, core.camera, width, height),
  ];
  const offsets = placeLabels(
    shown.map((label) => label.box),
    obstacles,
    { x: 0, y: 0, width, height },
  );
  shown.forEach(({ el }, i) => {
    const [dx, dy] = offsets[i]!;
    if (dx !== 0 || dy !== 0) el.style.transform += ` translate(${dx}px, ${dy}px)`;
  });
  const tipsText = JSON.stringify(tips.map(([x, y]) => [Math.round(x), Math.round(y)]));
  if (core.el.dataset.arrowTips !== tipsText) core.el.dataset.arrowTips = tipsText; // unchanged: not written again
}

/**
 * A figure's labels drawn where placeLabels puts them in the image, off its arrows' tips and its insets (grown by
 * their frames' line); the boxes written on the view's element.
 */
function drawFigureLabels(
  core: Core,
  g: CanvasRenderingContext2D,
  shot: { camera: THREE.PerspectiveCamera; rects: readonly Rect[]; scale: number },
): void {
  const { width, height } = g.canvas;
  const labels = figureLabels(core.scene, shot.camera, width, height);
  const tips = arrowTips(core.scene, shot.camera, width, height);
  const line = 2 * shot.scale;
  const insets = shot.rects.map((r) => ({
    x: r.x - line,
    y: r.y - line,
    width: r.width + 2 * line,
    height: r.height + 2 * line,
  }));
  const obstacles = [
    ...tips.map((tip) => tipBox(tip, TIP_HALF_PX * shot.scale)),
    ...insets,
    ...keptOffBoxes(core.scene, shot.camera, width, height),
  ];
  const boxes = labelBoxes(g, labels, shot.scale);
  const offsets = placeLabels(boxes, obstacles, { x: 0, y: 0, width, height });
  drawLabels(g, labels, shot.scale, offsets);
  const placed = boxes.map((box, i) => ({ ...box, x: box.x + offsets[i]![0], y: box.y + offsets[i]![1] }));
  core.el.dataset.figure = JSON.stringify({ width, height, labels: placed, tips, insets });
}

/** The insets' places in a figure of this size: each caption's band scaled as drawInsetFrames scales its caption. */
function figurePlaces(core: Core, width: number, height: number): InsetPlace[] {
  return core.insets.map(({ o, rect, caption }) => {
    const k = o.place(width, height, 0).width / Math.max(1, rect.width);
    return { frame: o.place(width, height, caption * k), caption: caption * k };
  });
}

/** Viewport.figure: the view drawn into a 2D canvas of its own, with its insets and labels. */
function figureOf(core: Core, draw: () => void): Viewport['figure'] {
  return (width, height, background) => {
    const transparent = background !== 'white';
    const image = h('canvas', { width, height });
    const g = image.getContext('2d');
    if (!g) throw new Error('no 2D canvas');
    if (!transparent) {
      g.fillStyle = '#ffffff';
      g.fillRect(0, 0, width, height);
    }
    const view = core.size.width > 0 ? core.size : { width, height };
    const shot = core.camera.clone();
    shot.aspect = width / height;
    shot.fov = exportFovDeg(core.camera.fov, view.width / view.height, shot.aspect);
    shot.updateProjectionMatrix();
    const places = figurePlaces(core, width, height);
    renderFigure(core, g, { camera: shot, places, transparent }, draw);
    const scale = labelScale(view.height, core.camera.fov, height, shot.fov);
    const rects = places.map(({ frame }) => frame);
    drawFigureLabels(core, g, { camera: shot, rects, scale });
    drawInsetFrames(core, g, rects);
    return background === 'dark' ? forDarkSlide(image) : image;
  };
}

/** The figure for a dark slide (issue 23): the same image through DARK_SLIDE_FILTER, its lines and labels light. */
function forDarkSlide(image: HTMLCanvasElement): HTMLCanvasElement {
  const dark = h('canvas', { width: image.width, height: image.height });
  const g = dark.getContext('2d');
  if (!g) throw new Error('no 2D canvas');
  g.filter = DARK_SLIDE_FILTER;
  g.drawImage(image, 0, 0);
  return dark;
}

/** Viewport.inset: a second view in a corner, with its frame and caption. */
function addInset(core: Core, requestRender: () => void, o: InsetOptions): Inset {
  o.camera.layers.enable(LAYER_INSET_ONLY);
  const frame = h(
    'div',
    { class: 'inset-frame', 'aria-hidden': 'true' },
    h('span', { class: 'inset-label', text: o.label }),
  );
  core.el.insertBefore(frame, core.reset);
  const inset: InsetEntry = { o, frame, rect: { x: 0, y: 0, width: 0, height: 0 }, caption: 0 };
  core.insets.push(inset);
  if (core.size.width > 0) placeInsets(core);
  requestRender();
  return {
    rect: () => inset.rect,
    contains: (at) =>
      at.px[0] >= inset.rect.x &&
      at.px[0] <= inset.rect.x + inset.rect.width &&
      at.px[1] >= inset.rect.y &&
      at.px[1] <= inset.rect.y + inset.rect.height,
  };
}

/** `radius`: the part of the scene that the home view keeps in view, whatever the shape of the view. */
export function createViewport(t: Translate, radius = 2): Viewport {
  const el = h('div', { class: 'viewport' });
  const scene = new THREE.Scene();
  const renderer = createRenderer();
  if (!renderer) return withoutWebgl(t, el, scene);
  const { core, lost } = createCore(t, radius, el, scene, renderer);
  const { draw, requestRender } = drawing(core);
  core.controls.addEventListener('change', requestRender);
  keyboardOrbit(core, requestRender);
  viewEvents(core, lost, { draw, requestRender });
  const handlers = pageDrags(core);
  const figure = figureOf(core, draw);
  registerFigureView({ el, render: figure });

  return {
    el,
    scene,
    camera: core.camera,
    webgl: true,
    requestRender,
    figure,
    describe(description) {
      // the label puts its own period after the description: a description that is a sentence brings one too
      const label = t('viewport.label', { description: description.trimEnd().replace(/\.+$/, '') });
      if (core.canvas.getAttribute('aria-label') !== label) core.canvas.setAttribute('aria-label', label);
    },
    frame(points) {
      core.framed = points;
      if (!core.atHome || core.size.width === 0) return;
      goHome(core);
      requestRender();
    },
    onDrag(handler) {
      handlers.push(handler);
    },
    inset: (o) => addInset(core, requestRender, o),
  };
}

// ---- issue 25 (affine's screw lane): bodies the labels keep off, on screen and in a figure alike ----

/** Marks `o` so that the view's labels keep off its box on screen: a body a label would otherwise hide. */
export function keepLabelsOff(o: THREE.Object3D): void {
  o.userData.keepLabelsOff = true;
}

/** The screen boxes (pixels of a `width` × `height` image, y down) of the visible objects marked by keepLabelsOff. */
export function keptOffBoxes(scene: THREE.Scene, camera: THREE.Camera, width: number, height: number): Box[] {
  const boxes: Box[] = [];
  const box = new THREE.Box3(),
    at = new THREE.Vector3();
  scene.traverseVisible((o) => {
    if (o.userData.keepLabelsOff !== true || !o.layers.test(camera.layers)) return;
    box.setFromObject(o);
    if (box.isEmpty()) return;
    const xs: number[] = [],
      ys: number[] = [];
    for (let i = 0; i < 8; i++) {
      at.set(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z);
      at.project(camera);
      if (at.z < -1 || at.z > 1) return; // partly behind the camera: no box to keep off
      const [x, y] = ndcToImage([at.x, at.y], width, height);
      xs.push(x);
      ys.push(y);
    }
    const [x, y] = [Math.min(...xs), Math.min(...ys)];
    boxes.push({ x, y, width: Math.max(...xs) - x, height: Math.max(...ys) - y });
  });
  return boxes;
}
