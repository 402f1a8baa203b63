/** Cam and View, their symbols and then their numbers, and how near each is to the other's inverse. */
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { Derived, State } from '../state';
import { COLORS } from './scene';
import { colour, texCam, texView } from './tex';

const CAM_SYMBOLS =
  `\\begin{pmatrix}${colour(COLORS.right, '\\textit{right}')} & ${colour(COLORS.up, '\\textit{up}')} & ` +
  `${colour(COLORS.back, '\\textit{back}')} & ${colour(COLORS.eye, '\\textit{eye}')}\\\\ 0&0&0&1\\end{pmatrix}`;
const VIEW_SYMBOLS = `\\begin{pmatrix} O^{\\mathsf T} & -O^{\\mathsf T}\\,\\textit{eye}\\\\ 0 & 1\\end{pmatrix}`;

export function matricesCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const camFormula = formula();
  const viewFormula = formula();
  const bothFormula = formula(); // a compact embed: the two, their numbers only
  const productNote = h('p', { class: 'value secondary' }); // a compact embed has no room for it under the two matrices
  const el = cardSection(
    'card camera-matrices',
    'camera-matrices-heading',
    t('camera.matrices'),
    h('p', { class: 'explain', text: t('camera.matricesIntro') }),
    camFormula.el,
    viewFormula.el,
    productNote,
    h('div', { class: 'camera-compact-only' }, bothFormula.el),
  );
  return {
    id: 'matrices',
    el,
    update(_state, d) {
      const cam = texCam(format, d.camera.Cam),
        view = texView(format, d.camera.View);
      // the symbols, then the numbers under them: one line would not fit a card at 1024 px (nor a compact embed)
      camFormula.set(`\\begin{aligned}\\mathrm{Cam} &= ${CAM_SYMBOLS}\\\\ &= ${cam}\\end{aligned}`);
      viewFormula.set(`\\begin{aligned}\\mathrm{View} &= ${VIEW_SYMBOLS}\\\\ &= ${view}\\end{aligned}`);
      bothFormula.set(`\\begin{aligned}\\mathrm{Cam} &= ${cam}\\\\ \\mathrm{View} &= ${view}\\end{aligned}`);
      setText(
        productNote,
        t('camera.product', {
          error: format.magnitude(d.camViewError, 'error'),
          error2: format.magnitude(d.viewCamError, 'error'),
        }),
      );
    },
  };
}
