/** src/ui/view-drag.ts: during a drag in a 3D view, the work that can wait runs once, at the drag's end. */
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { viewDrags } from '../../src/ui/view-drag';

/** A window of plain events: `press` on the view or elsewhere, `lift` the pointer. */
function setUp() {
  const target = new EventTarget();
  const onView = new EventTarget();
  const drags = viewDrags(target, (t) => t === onView);
  const send = (on: EventTarget, type: string, pointerId = 1) => {
    const e = new Event(type);
    Object.defineProperty(e, 'pointerId', { value: pointerId });
    Object.defineProperty(e, 'target', { value: on });
    target.dispatchEvent(e);
  };
  return {
    drags,
    press: (pointerId = 1) => send(onView, 'pointerdown', pointerId),
    pressElsewhere: (pointerId = 1) => send(target, 'pointerdown', pointerId),
    lift: (pointerId = 1) => send(onView, 'pointerup', pointerId),
    cancel: (pointerId = 1) => send(onView, 'pointercancel', pointerId),
    blur: () => target.dispatchEvent(new Event('blur')),
  };
}

describe('viewDrags (issue 24, drags)', () => {
  beforeEach(() => void vi.useFakeTimers());
  afterEach(() => void vi.useRealTimers());

  it('runs work at once when no drag is under way, and for a press outside the views', () => {
    const s = setUp();
    const work = vi.fn();
    s.drags.after(work);
    expect(work).toHaveBeenCalledTimes(1);
    s.pressElsewhere();
    s.drags.after(work);
    expect(work).toHaveBeenCalledTimes(2);
  });

  it('keeps the work of a drag until its end, in the task after the release, each piece once', () => {
    const s = setUp();
    const write = vi.fn();
    const pass = vi.fn();
    s.press();
    s.drags.after(write);
    s.drags.after(pass);
    s.drags.after(write);
    vi.runAllTimers();
    expect(write).not.toHaveBeenCalled();
    s.lift();
    expect(write).not.toHaveBeenCalled(); // the release's own handlers come first
    vi.runAllTimers();
    expect(write).toHaveBeenCalledTimes(1);
    expect(pass).toHaveBeenCalledTimes(1);
    s.drags.after(write);
    expect(write).toHaveBeenCalledTimes(2);
  });

  it('ends with the last pointer of a pinch, on a cancel, or when the window loses the focus', () => {
    const s = setUp();
    const work = vi.fn();
    s.press(1);
    s.press(2);
    s.drags.after(work);
    s.lift(1);
    vi.runAllTimers();
    expect(work).not.toHaveBeenCalled();
    s.cancel(2);
    vi.runAllTimers();
    expect(work).toHaveBeenCalledTimes(1);
    s.press(3);
    s.drags.after(work);
    s.blur();
    expect(work).toHaveBeenCalledTimes(2);
    s.drags.after(work);
    expect(work).toHaveBeenCalledTimes(3);
  });
});
