/** The lecture's affine exercises: a link to their sheet on the exercises page. */
import { h } from '../../../ui/dom';
import { siblingHref } from '../../../ui/links';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { LECTURE_EXERCISES, type Derived, type State } from '../state';

export function exercisesCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const el = cardSection(
    'card secondary',
    'transforms-exercises-heading',
    t('transforms.exercisesHeading'),
    h(
      'p',
      {},
      t('transforms.exercisesNote'),
      ' ',
      t('transforms.exercisesGo'),
      ' ',
      h('a', {
        href: `${siblingHref('exercises', ctx.lang, ctx.angleUnit)}&sheet=${LECTURE_EXERCISES.join(',')}`,
        text: t('transforms.exercisesLink'),
      }),
      '.',
    ),
  );
  return { id: 'exercises', el };
}
