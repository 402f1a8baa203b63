/** One sentence per verdict, in both languages (the engine has no DOM and no i18n module). */
import type { Lang, Mistake } from './types';

type Key = Mistake | 'correct' | 'wrong';

const MESSAGES: Record<Lang, Record<Key, string>> = {
  en: {
    correct: 'Correct (to within 10⁻³ on each number, up to equivalent forms).',
    wrong: 'Not the right answer: compare your numbers with the statement step by step, or open a hint.',
    transposed: 'This is the transpose of the right matrix (or of its rotation block): rows and columns swapped.',
    'reversed-order': 'The factors are multiplied the other way round: the product does not commute, and the right one acts first.',
    'degrees-radians': 'Degrees and radians mixed up: the angle was used or given in the other unit.',
    passive: 'This is the inverse rotation (Rᵀ, q*): the passive form, which turns the frame instead of the object.',
    'not-normalized': 'The direction is right but not the length: a unit value is asked, divide by its norm.',
    'long-path': 'This goes the long way round: when q1 · q2 < 0, take −q2 before interpolating.',
    'not-inverse-transpose': 'Normals take N = (M⁻¹)ᵀ: not M, not M⁻¹, not Mᵀ (only for a rotation are they all alike).',
    'translation-sign': 'The linear part is right but not the translation: check its sign and which side R acts on.',
    malformed: 'The answer does not have the expected shape, or a number is not finite.',
    'sphere-only': 'Past d = 1/√2 the lecture’s ArcBall leaves the sphere for the hyperbola z = 1/(2d).',
    'slide-k-squared': 'K² = n nᵀ − I, not n nᵀ: the slide’s summary writes K² where it means n nᵀ (its full matrix is right). Use cos θ I + sin θ K + (1 − cos θ) n nᵀ, or I + sin θ K + (1 − cos θ) K², the same matrix.',
  },
  fr: {
    correct: 'Juste (à 10⁻³ près sur chaque nombre, aux formes équivalentes près).',
    wrong: 'Ce n’est pas la bonne réponse : reprenez l’énoncé pas à pas, ou ouvrez un indice.',
    transposed: 'C’est la transposée de la bonne matrice (ou de son bloc de rotation) : lignes et colonnes échangées.',
    'reversed-order': 'Les facteurs sont multipliés dans l’autre ordre : le produit ne commute pas, et c’est celui de droite qui agit d’abord.',
    'degrees-radians': 'Degrés et radians confondus : l’angle a été pris ou donné dans l’autre unité.',
    passive: 'C’est la rotation inverse (Rᵀ, q*) : la forme passive, qui fait tourner le repère au lieu de l’objet.',
    'not-normalized': 'La direction est bonne, pas la longueur : une valeur unitaire est demandée, divisez par sa norme.',
    'long-path': 'Ce chemin fait le grand tour : si q1 · q2 < 0, prenez −q2 avant d’interpoler.',
    'not-inverse-transpose': 'Les normales se transforment par N = (M⁻¹)ᵀ : ni M, ni M⁻¹, ni Mᵀ (elles ne coïncident que pour une rotation).',
    'translation-sign': 'La partie linéaire est juste, pas la translation : vérifiez son signe et de quel côté R agit.',
    malformed: 'La réponse n’a pas la forme attendue, ou un nombre n’est pas fini.',
    'sphere-only': 'Au-delà de d = 1/√2, l’ArcBall du cours quitte la sphère pour l’hyperbole z = 1/(2d).',
    'slide-k-squared': 'K² = n nᵀ − I, et non n nᵀ : le résumé du cours écrit K² là où il faut lire n nᵀ (sa matrice développée, elle, est juste). Prenez cos θ I + sin θ K + (1 − cos θ) n nᵀ, ou I + sin θ K + (1 − cos θ) K², qui est la même matrice.',
  },
};

export function message(key: Key, lang: Lang): string {
  return MESSAGES[lang][key];
}
