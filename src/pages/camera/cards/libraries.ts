/**
 * lookAt in three.js, gl-matrix and glm for the camera as it is: the code with the page's numbers, what each call
 * returns (as the library stores it, then as a matrix) and what it is for the page: its View, its Cam, Cam's rotation.
 */
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import { codeBlock } from '../../../ui/code';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { mat4 } from '../../../math';
import type { MessageKey, Translate } from '../../../i18n';
import { lookAtCamera, lookAtOf, type Derived, type State } from '../state';
import {
  GL_MATRIX_EPSILON,
  LIBRARIES,
  librariesAtSingular,
  librarySnippets,
  storedText,
  upCrossBack,
  type Library,
  type LibraryResult,
  type LookAtInputs,
  type Relation,
  type SingularOutcome,
} from '../libraries';
import { texCam, texView } from './tex';

const HEADING: Readonly<Record<Library, MessageKey>> = {
  three: 'camera.libsThree',
  glMatrix: 'camera.libsGlMatrix',
  glm: 'camera.libsGlm',
};
const NOTES: Readonly<Record<Library, readonly MessageKey[]>> = {
  three: ['camera.libsThreeNote', 'camera.libsMatrix4Note'],
  glMatrix: ['camera.libsGlMatrixNote'],
  glm: ['camera.libsGlmNote'],
};
const RELATION_TEXT: Readonly<Record<Relation, MessageKey>> = {
  view: 'camera.libsIsView',
  cam: 'camera.libsIsCam',
  camRotation: 'camera.libsIsRotation',
  identity: 'camera.libsIsIdentity',
  none: 'camera.libsIsNone',
};
const SINGULAR_TEXT: Readonly<Record<SingularOutcome, MessageKey>> = {
  nudges: 'camera.libsThreeNudges',
  identity: 'camera.libsGlMatrixIdentity',
  zeroRows: 'camera.libsGlMatrixZeroRows',
  nan: 'camera.libsGlmNaN',
  rounding: 'camera.libsRounding',
};
const LIBRARY_NAME: Readonly<Record<Library, string>> = { three: 'three.js', glMatrix: 'gl-matrix', glm: 'glm' };

/**
 * What each library does with look-at inputs the page's camera.lookAt refuses (librariesAtSingular): one sentence
 * each, after a lead-in; here in the card and at a look-at field that refuses them.
 */
export function singularText(t: Translate, format: PageContext<State>['format'], inputs: LookAtInputs): string {
  const outcomes = librariesAtSingular(inputs);
  const cross = format.magnitude(upCrossBack(inputs), 'error');
  return [
    t('camera.libsSingular'),
    ...LIBRARIES.map((library) => t(SINGULAR_TEXT[outcomes[library]], { library: LIBRARY_NAME[library], cross })),
  ].join(' ');
}

/** The most results a library returns (three.js: matrixWorld, matrixWorldInverse, rotation). */
const MAX_RESULTS = 3;

/** One returned matrix: its stored numbers beside the matrix they are, and what it is. */
function resultView(ctx: PageContext<State>) {
  const { t, format } = ctx;
  const caption = h('p', { class: 'camera-lib-caption secondary' });
  // output, not code to copy: focusable for its scrolling, no Copy button
  const stored = h('pre', { class: 'matrix-code', tabindex: 0 });
  const matrix = formula();
  const says = h('p', {});
  const el = h(
    'div',
    { class: 'camera-lib-result' },
    caption,
    h('div', { class: 'camera-lib-pair secondary' }, stored, matrix.el),
    says,
  );
  const show = (r: LibraryResult | undefined) => {
    el.hidden = r === undefined;
    if (!r) return;
    const name = t('camera.libsStored', { expr: r.expr });
    setText(caption, name);
    if (stored.getAttribute('aria-label') !== name) stored.setAttribute('aria-label', name);
    setText(stored, storedText(r.stored, format.decimals('entry')));
    matrix.set(
      r.relation === 'view'
        ? texView(format, r.matrix)
        : r.relation === 'cam' || r.relation === 'camRotation'
          ? texCam(format, r.matrix)
          : format.texMatrix(mat4.toRows(r.matrix), 'entry'),
    );
    setText(
      says,
      t(RELATION_TEXT[r.relation], {
        expr: r.expr,
        error: format.magnitude(r.error, 'error'),
        epsilon: format.magnitude(GL_MATRIX_EPSILON, 'error'),
      }),
    );
  };
  return { el, show };
}

/** A library's heading, its notes, its code, and the results under it. */
function libraryView(ctx: PageContext<State>, library: Library) {
  const { t } = ctx;
  const code = codeBlock(t, { label: t(HEADING[library]) });
  const results = Array.from({ length: library === 'three' ? MAX_RESULTS : 1 }, () => resultView(ctx));
  const el = h(
    'div',
    { class: 'camera-lib', 'data-library': library },
    h('h3', { text: t(HEADING[library]) }),
    ...NOTES[library].map((key) => h('p', { class: 'explain secondary', text: t(key) })),
    code.el,
    ...results.map((r) => r.el),
  );
  return { el, code, results };
}

export function librariesCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const views = LIBRARIES.map((library) => libraryView(ctx, library));
  const refused = h('p', { class: 'warning', role: 'status' });
  const singular = h('p', { class: 'explain' });
  const body = h('div', {}, ...views.map((v) => v.el));
  const el = cardSection(
    'card secondary camera-libraries',
    'camera-libraries-heading',
    t('camera.libs'),
    // a compact embed (a slide's focus) keeps the code and what each result is: the notes and numbers are secondary
    h('p', { class: 'explain secondary', text: t('camera.libsIntro') }),
    refused,
    singular,
    body,
  );
  return {
    id: 'libraries',
    el,
    update(state, d) {
      const inputs = lookAtOf(state);
      const accepted = lookAtCamera(inputs.eye, inputs.target, inputs.up);
      // the spherical camera at a pole: up y along the view direction, the libraries would divide by 0
      setText(refused, accepted.ok ? '' : t('camera.poleRefusal', { math: accepted.message }));
      // not only hidden: what each library does there instead
      setText(singular, accepted.ok ? '' : singularText(t, ctx.format, inputs));
      singular.hidden = accepted.ok;
      body.hidden = !accepted.ok;
      if (!accepted.ok) return;
      const snippets = librarySnippets(inputs, d.camera);
      snippets.forEach((s, i) => {
        const view = views[i]!;
        view.code.set(s.code);
        view.results.forEach((r, j) => r.show(s.results[j]));
      });
    },
  };
}
