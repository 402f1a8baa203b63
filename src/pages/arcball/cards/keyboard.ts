/**
 * The keyboard's trackball: a button that, focused, shows a cursor on the screen (a ring in the stage's screen frame);
 * the arrows move it, Enter or Space presses and releases it, and a pressed cursor drags the object as the mouse does.
 */
import * as THREE from 'three';
import { h, setText } from '../../../ui/dom';
import type { PageContext } from '../../../ui/page';
import { quat, type Vec2 } from '../../../math';
import { SCREEN_RADIUS, withCursorMove, type Press, type State } from '../state';
import { COLORS } from './scene';
import type { Stage } from './stage';

const KEY_STEP = 0.05;

/** The ring that shows the keyboard's cursor on the screen, hidden until the pad is focused. */
function cursorRing(stage: Stage) {
  const ring = new THREE.Mesh(
    new THREE.TorusGeometry(0.09, 0.018, 10, 40),
    new THREE.MeshBasicMaterial({ color: COLORS.keyboard }),
  );
  ring.visible = false;
  stage.screen.add(ring);
  return (p: Vec2 | null, pressed: boolean) => {
    ring.visible = p !== null;
    if (p) ring.position.set(p[0], p[1], 0.005);
    ring.scale.setScalar(pressed ? 0.7 : 1);
    stage.viewport.requestRender();
  };
}

/** The cursor moved by an arrow key (Shift: a fifth of the step), kept on the drawn screen; null for another key. */
function moved(cursor: Vec2, e: KeyboardEvent): Vec2 | null {
  const step = e.shiftKey ? KEY_STEP / 5 : KEY_STEP;
  const move = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] }[e.key];
  if (!move) return null;
  const [x, y] = [cursor[0] + move[0]!, cursor[1] + move[1]!];
  const k = Math.min(1, SCREEN_RADIUS / Math.hypot(x, y));
  return [Math.round(x * k * 1e6) / 1e6, Math.round(y * k * 1e6) / 1e6];
}

export function keyboardPad(ctx: PageContext<State>, stage: Stage): HTMLElement {
  const { t } = ctx;
  const showCursor = cursorRing(stage);
  const pad = h('button', {
    type: 'button',
    class: 'quiet arcball-pad',
    text: t('arcball.keyboard'),
    'aria-describedby': 'arcball-pad-help arcball-pad-status',
  });
  const padStatus = h('p', { class: 'value', id: 'arcball-pad-status', 'aria-live': 'polite' });
  let cursor: Vec2 = [0, 0];
  let press: Press | null = null;
  const showPad = () => {
    const p = ctx.format.tuple(cursor, 'length');
    setText(padStatus, t(press ? 'arcball.keyboardDown' : 'arcball.keyboardUp', { p }));
    showCursor(cursor, press !== null);
  };
  pad.addEventListener('focus', showPad);
  pad.addEventListener('blur', () => {
    press = null;
    setText(padStatus, '');
    showCursor(null, false);
  });
  pad.addEventListener('keydown', (e) => {
    if (e.key === 'Enter' || e.key === ' ') {
      e.preventDefault(); // not a click: the key presses or releases the cursor
      press = press ? null : { from: cursor, q0: quat.normalize(ctx.getState().q) };
      showPad();
      return;
    }
    const next = moved(cursor, e);
    if (!next) return;
    e.preventDefault();
    if (press) ctx.setState(withCursorMove(ctx.getState(), press, cursor, next));
    cursor = next;
    showPad();
  });
  pad.addEventListener('click', (e) => {
    if (e.detail === 0) return; // from the keyboard: handled above
    pad.focus();
  });
  return h(
    'div',
    { class: 'arcball-keyboard' },
    pad,
    h('p', { class: 'explain', id: 'arcball-pad-help', text: t('arcball.keyboardHelp') }),
    padStatus,
  );
}
