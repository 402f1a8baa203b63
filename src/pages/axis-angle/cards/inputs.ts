/** The page's small inputs: a typed vector, a quiet button. */
import { h } from '../../../ui/dom';
import { numbersField } from '../../../ui/widgets';
import type { PageContext } from '../../../ui/page';
import type { Vec3 } from '../../../math';
import type { State } from '../state';

/** A typed vector: taken, or the field's message and the state kept. */
export function vectorField(
  ctx: PageContext<State>,
  label: string,
  refused: string,
  take: (s: State, v: Vec3) => State | null,
): ReturnType<typeof numbersField> {
  return numbersField({
    label,
    count: 3,
    t: ctx.t,
    lang: ctx.lang,
    onCommit: (values) => {
      const next = take(ctx.getState(), values as unknown as Vec3);
      if (!next) return refused;
      ctx.setState(next);
      return null;
    },
  });
}

export function quietButton(text: string, onClick: () => void): HTMLButtonElement {
  const b = h('button', { type: 'button', class: 'quiet', text });
  b.addEventListener('click', onClick);
  return b;
}
