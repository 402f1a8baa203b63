/** src/ui/card-schedule.ts: cards off screen follow in idle time, each given the state it last showed. */
import { describe, expect, it } from 'vitest';
import type { Card } from '../../src/ui/card';
import { scheduleCards, type ScheduleHooks } from '../../src/ui/card-schedule';

type Seen = [state: number, previous: number | undefined];

/** Cards whose elements are plain objects, a screen that says which are near, an idle queue run by hand. */
function setUp(ids: readonly string[], nearIds: Set<string>) {
  const shown = new Map<string, Seen[]>(ids.map((id) => [id, []]));
  const cards: Card<number, string>[] = ids.map((id) => ({
    id,
    el: { id } as unknown as HTMLElement,
    update: (state, _derived, previous) => shown.get(id)!.push([state, previous]),
  }));
  const idle: (() => void)[] = [];
  let seen: (el: HTMLElement) => void = () => undefined;
  let print: () => void = () => undefined;
  const hooks: ScheduleHooks = {
    near: (el) => nearIds.has(el.id),
    idle: (pass) => void idle.push(pass),
    watch: (_els, onSeen) => void (seen = onSeen),
    beforePrint: (all) => void (print = all),
  };
  const runIdle = () => idle.splice(0).forEach((pass) => pass());
  const comeNear = (id: string) => {
    nearIds.add(id);
    seen(cards.find((c) => c.id === id)!.el);
  };
  return { shown, cards, hooks, idle, runIdle, comeNear, print: () => print() };
}

describe('scheduleCards (issue 24, item 2)', () => {
  it('updates the cards near the screen at once, the others in one idle pass per burst', () => {
    const s = setUp(['stage', 'a', 'far'], new Set(['stage', 'a']));
    const schedule = scheduleCards(s.cards, s.hooks);
    schedule.show(1, 'd1');
    expect(s.shown.get('stage')).toEqual([[1, undefined]]);
    expect(s.shown.get('far')).toEqual([]);
    schedule.show(2, 'd2');
    schedule.show(3, 'd3');
    expect(s.idle).toHaveLength(1); // coalesced
    expect(s.shown.get('a')).toEqual([
      [1, undefined],
      [2, 1],
      [3, 2],
    ]);
    s.runIdle();
    // the far card shows the latest state once, as its first update
    expect(s.shown.get('far')).toEqual([[3, undefined]]);
    schedule.show(4, 'd4');
    s.runIdle();
    expect(s.shown.get('far')).toEqual([
      [3, undefined],
      [4, 3],
    ]);
  });

  it('a far card gets the state it last showed as previous, however many it skipped', () => {
    const s = setUp(['stage', 'far'], new Set(['stage']));
    const schedule = scheduleCards(s.cards, s.hooks);
    schedule.show(1, 'd');
    s.runIdle();
    for (const state of [2, 3, 4]) schedule.show(state, 'd');
    s.runIdle();
    expect(s.shown.get('far')).toEqual([
      [1, undefined],
      [4, 1],
    ]);
  });

  it('a card coming near the screen is brought up to date at once; a pass after it has nothing left to do', () => {
    const s = setUp(['stage', 'far'], new Set(['stage']));
    const schedule = scheduleCards(s.cards, s.hooks);
    schedule.show(1, 'd');
    s.comeNear('far');
    expect(s.shown.get('far')).toEqual([[1, undefined]]);
    s.runIdle();
    s.comeNear('far');
    expect(s.shown.get('far')).toEqual([[1, undefined]]);
  });

  it('print brings every card up to date; an eager card (a link focuses it) never waits', () => {
    const s = setUp(['stage', 'focused', 'far'], new Set(['stage']));
    const schedule = scheduleCards(s.cards, s.hooks, { eager: (card) => card.id === 'focused' });
    schedule.show(1, 'd');
    expect(s.shown.get('focused')).toEqual([[1, undefined]]);
    expect(s.shown.get('far')).toEqual([]);
    s.print();
    expect(s.shown.get('far')).toEqual([[1, undefined]]);
  });

  it('reads every nearness before the first update (one layout), and measures each first update once', () => {
    const order: string[] = [];
    const s = setUp(['stage', 'a'], new Set(['stage', 'a']));
    const hooks = { ...s.hooks, near: (el: HTMLElement) => (order.push(`near ${el.id}`), true) };
    const cards = s.cards.map((card) => ({ ...card, update: () => void order.push(`update ${card.id}`) }));
    const first: string[] = [];
    const schedule = scheduleCards(cards, hooks, { firstUpdate: (card, run) => (first.push(card.id), run()) });
    schedule.show(1, 'd');
    schedule.show(2, 'd');
    expect(order.slice(0, 4)).toEqual(['near stage', 'near a', 'update stage', 'update a']);
    expect(first).toEqual(['stage', 'a']);
  });
});
