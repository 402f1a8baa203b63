/** Why N = (M⁻¹)ᵀ, live with the current M at the first arrow; and what N = M gives instead. */
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { mat3, vec3 } from '../../../math';
import { readings, type Readings } from '../readings';
import type { Derived, Sample, State } from '../state';

const T = '^{\\mathsf T}';

/** Steps 1 to 3 at sample s: n ⟂ t, t′ = M t, and (N n)ᵀ(M t) = nᵀ(NᵀM) t. */
function firstSteps(d: Derived, s: Sample, read: Readings): [string, string, string] {
  const dot = (x: number) => read.format.tex(x, 'dot');
  const N = d.kind === 'singular' ? 'C' : 'N';
  return [
    `\\begin{aligned}n &= ${read.texTuple(s.n)}\\\\ t &= ${read.texTuple(s.t)}\\\\ n\\cdot t &= ${dot(vec3.dot(s.n, s.t))}\\end{aligned}`,
    `\\begin{aligned}t' &= M\\,t = ${read.texTuple(s.tPrime, 'scientific')}\\\\ n' \\cdot t' &= 0\\ \\Rightarrow\\ (N n)${T}(M t) = 0\\end{aligned}`,
    `\\begin{aligned}(${N}\\,n)${T}(M\\,t) &= n${T}(${N}${T}M)\\,t\\\\ &= ${dot(vec3.dot(s.n, mat3.transformVector(d.NtM, s.t)))}\\end{aligned}`,
  ];
}

/** Step 4: N from NᵀM = I, or the cofactor matrix C when M is singular. */
function lastStep(d: Derived, read: Readings): string {
  const tex = read.texMatrix;
  return d.kind === 'singular'
    ? `\\begin{gathered}C = \\det(M)\\,(M^{-1})${T} = ${tex(d.C)}\\\\ C${T}M = \\det(M)\\,I = ${tex(d.NtM)}\\end{gathered}`
    : `\\begin{gathered}N${T}M = \\mathrm{Id}\\ \\Rightarrow\\ N = (M^{-1})${T} = ${tex(d.N!)}\\\\ N${T}M = ${tex(d.NtM)}\\end{gathered}`;
}

/** With N = M: (M n)ᵀ(M t) = nᵀ(MᵀM) t at sample s, 0 only when MᵀM is a multiple of I (or n happens to fit). */
function wrongTex(d: Derived, s: Sample | undefined, read: Readings): string {
  const MtM = read.texMatrix(d.MtM);
  if (!s) return `M${T}M = ${MtM}`;
  const dot = read.format.tex(
    vec3.dot(s.n, mat3.transformVector(d.MtM, s.t)),
    'dot',
    s.wrongPerpendicular ? 'zero' : 'scientific',
  );
  return `\\begin{gathered}M${T}M = ${MtM}\\\\ (M n)${T}(M t) = n${T}(M${T}M)\\,t = ${dot}\\end{gathered}`;
}

export function derivationCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const read = readings(ctx.format);
  const steps = [formula(), formula(), formula(), formula()];
  const notes = steps.map(() => h('p', { class: 'explain' }));
  const wrongFormula = formula();
  const wrongNote = h('p', { class: 'explain' });
  const el = cardSection(
    'card secondary',
    'normals-derivation-heading',
    t('normals.derivationHeading'),
    h('p', { class: 'explain', text: t('normals.derivationIntro') }),
    h('ol', { class: 'steps' }, ...steps.map((f, i) => h('li', {}, notes[i]!, f.el))),
    h('h3', { text: t('normals.wrongHeading') }),
    wrongFormula.el,
    wrongNote,
  );
  return {
    id: 'derivation',
    el,
    update(_state, d) {
      const s = d.samples[0];
      if (s) {
        firstSteps(d, s, read).forEach((tex, i) => {
          setText(notes[i]!, t((['normals.step1', 'normals.step2', 'normals.step3'] as const)[i]!));
          steps[i]!.set(tex);
        });
      }
      setText(notes[3]!, t(d.kind === 'singular' ? 'normals.step4Singular' : 'normals.step4'));
      steps[3]!.set(lastStep(d, read));
      wrongFormula.set(wrongTex(d, s, read));
      setText(
        wrongNote,
        d.claims.wrongNote === 'similar'
          ? t('normals.wrongNoteSimilar', { s: read.uniformScale(d) })
          : d.claims.wrongNote === 'normalHere'
            ? t('normals.wrongNoteHere')
            : t('normals.wrongNote'),
      );
    },
  };
}
