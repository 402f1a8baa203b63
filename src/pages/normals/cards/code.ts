/** Code: the lecture's GLSL, what to write instead, the uniform for this M, and three.js. */
import { h, setText } from '../../../ui/dom';
import { codeBlock } from '../../../ui/code';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { mat4 } from '../../../math';
import { GLSL_LECTURE, glslFixed, threeSnippet, uniformSnippet, type Derived, type State } from '../state';

export function codeCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, lang, format } = ctx;
  const lectureCode = codeBlock(t, { label: t('normals.glslLecture') });
  lectureCode.set(GLSL_LECTURE);
  const wNote = h('p', {});
  const fixedCode = codeBlock(t, { label: t('normals.glslFixed') });
  fixedCode.set(glslFixed(lang));
  const uniformCode = codeBlock(t, { label: t('normals.glslUniform') });
  const threeCode = codeBlock(t, { label: t('normals.threeCode') });
  const el = cardSection(
    'card secondary',
    'normals-code-heading',
    t('normals.codeHeading'),
    lectureCode.el,
    wNote,
    fixedCode.el,
    h('p', { class: 'explain', text: t('normals.fixedWhy') }),
    uniformCode.el,
    threeCode.el,
    h('p', { text: t('normals.threeOwn') }),
  );
  return {
    id: 'code',
    el,
    update(_state, d) {
      if (d.model4NormalT && d.samples[0] && d.w !== null) {
        const last = mat4.toRows(d.model4NormalT)[3]!;
        setText(
          wNote,
          t('normals.wNote', {
            offset: format.tuple(d.layout.offset, 'entry'),
            row: format.tuple(last, 'entry'),
            w: format.number(d.w, 'entryFull'),
          }),
        );
      } else setText(wNote, t('normals.wNoteSingular'));
      uniformCode.set(uniformSnippet(d, lang));
      threeCode.set(threeSnippet(d, lang));
    },
  };
}
