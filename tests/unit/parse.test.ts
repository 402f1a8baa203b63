import { describe, expect, it } from 'vitest';
import { fieldText, parseAngle, parseMatrix, parseNumbers, type MatrixParse } from '../../src/ui/parse';
import { formatMatrix, LAYOUTS } from '../../src/ui/readout';
import { translator, type Lang } from '../../src/i18n';
import { mat3 } from '../../src/math';

const ok = (values: number[]) => ({ ok: true, values });
const whole = (r: MatrixParse) => {
  if (!r.ok || r.kind !== 'whole') throw new Error(`not a whole matrix: ${JSON.stringify(r)}`);
  return r.whole;
};
const said = (r: { ok: boolean; key?: string; vars?: Record<string, string | number> }, lang: Lang = 'en') =>
  r.ok ? 'ok' : translator(lang)(r.key as never, r.vars);

describe('one rule for lists and decimal marks, per language', () => {
  it.each([
    ['1, 2, 3', [1, 2, 3]],
    ['[1 2 3]', [1, 2, 3]],
    ['(1;2;3)', [1, 2, 3]],
    ['1.5; 2; −3', [1.5, 2, -3]],
    ['  [ -1e-3, .5, 7. ] ', [-0.001, 0.5, 7]],
    ['{1; 0; 0}', [1, 0, 0]],
    ['1,0,0', [1, 0, 0]],
    ['1\t0\t0\n', [1, 0, 0]],
  ])('English: %j', (text, values) => {
    expect(parseNumbers(text, 3, 'en')).toEqual(ok(values));
  });
  it.each([
    ['1,5 ; 2 ; −3', [1.5, 2, -3]],
    ['1,5 2,5 3', [1.5, 2.5, 3]],
    ['1,0,0', [1, 0, 0]],
    ['1, 0, 0', [1, 0, 0]],
    ['[0.5,1,2]', [0.5, 1, 2]],
    ['0.5,1 ; 2', [0.5, 1, 2]],
    ['1,5, 2, 3', [1.5, 2, 3]],
    ['(0,25;0;1)', [0.25, 0, 1]],
  ])('French: %j', (text, values) => {
    expect(parseNumbers(text, 3, 'fr')).toEqual(ok(values));
  });
  it('a comma between two digits is two numbers in English, one decimal number in French', () => {
    expect(said(parseNumbers('1,0', 3, 'en'))).toBe(
      'Expected 3 numbers, got 2: read as 1 | 0. In English the decimal mark is a point: write 0.3, not 0,3.',
    );
    expect(said(parseNumbers('1,0', 3, 'fr'), 'fr')).toBe('3 nombres attendus, il y en a 1 : 1.');
  });
  it('a wrong count with a comma between digits says how to write a decimal (0,3; 0,2 typed in English)', () => {
    expect(said(parseNumbers('0,3; 0,2', 2, 'en'))).toBe(
      'Expected 2 numbers, got 4: read as 0 | 3 | 0 | 2. In English the decimal mark is a point: write 0.3, not 0,3.',
    );
  });
  it('a wrong count says how the text was read, with the right plural and the language’s decimals', () => {
    expect(said(parseNumbers('1 0 0', 4, 'en'))).toBe('Expected 4 numbers, got 3: read as 1 | 0 | 0.');
    expect(said(parseNumbers('1,0,0', 4, 'fr'), 'fr')).toBe('4 nombres attendus, il y en a 3 : 1 | 0 | 0.');
    expect(said(parseNumbers('1,5 2', 3, 'fr'), 'fr')).toBe('3 nombres attendus, il y en a 2 : 1,5 | 2.');
    expect(said(parseNumbers('0.5 -2', 1, 'en'))).toBe('Expected one number, got 2: read as 0.5 | −2.');
    expect(said(parseNumbers('  ', 3, 'en'))).toBe('Empty: type 3 numbers.');
  });
  it.each(['a, b, c', 'NaN, 1, 2', 'Infinity 1 2', '<img src=x>', '0x10, 1, 2', '1, x, 3', 'abc 1 2', '1 2 3 abc'])(
    'rejects %j as not a number, quoting it',
    (text) => {
      const r = parseNumbers(text, 3, 'en');
      expect(r.ok === false && r.key).toBe('input.invalidNumber');
    },
  );
  it.each(['1/2, 0, 0', '0, 0, 1/2', '0 1/2 0', '1, 2, 3 %', '½, 0, 0'])(
    'never drops a token that is not a number: %j',
    (text) => {
      for (const lang of ['en', 'fr'] as const) {
        const r = parseNumbers(text, 3, lang);
        expect(r.ok === false && r.key, `${lang}: ${said(r)}`).toBe('input.invalidNumber');
      }
      expect(said(parseNumbers('1/2, 0, 0', 3, 'en'))).toMatch(/^Not a number: “1\/2”\./);
    },
  );
  it('code punctuation before the numbers is skipped: a prompt, an assignment', () => {
    expect(parseNumbers('>>> np.array([0., 0., 1.])', 3, 'en')).toEqual(ok([0, 0, 1]));
    expect(parseNumbers('v := (1, 2, 3)', 3, 'en')).toEqual(ok([1, 2, 3]));
  });
  it('spreadsheet cells (tabs): a cell’s comma is its decimal mark in both languages; 1,000 is asked about in English', () => {
    expect(parseNumbers('0,8067\t-0,1422\t0', 3, 'en')).toEqual(ok([0.8067, -0.1422, 0]));
    expect(whole(parseMatrix('0,6\t-0,8\t0\n0,8\t0,6\t0\n0\t0\t1', 3, 'en')).rows).toEqual([
      [0.6, -0.8, 0],
      [0.8, 0.6, 0],
      [0, 0, 1],
    ]);
    expect(parseNumbers('1.5\t2\t3', 3, 'en')).toEqual(ok([1.5, 2, 3]));
    expect(said(parseNumbers('1,000\t0\t0', 3, 'en'))).toBe(
      '“1,000”: a thousands separator or a decimal comma? Write 1000 or 1.000.',
    );
    expect(parseNumbers('1,000\t0\t0', 3, 'fr')).toEqual(ok([1, 0, 0]));
  });
  it('English spreadsheet cells with decimal commas (tabs between them): read as decimals when any cell cannot be a thousands group', () => {
    expect(parseNumbers('0,682\t0,5\t-0,534', 3, 'en')).toEqual(ok([0.682, 0.5, -0.534]));
    expect(parseNumbers('0,682\t1,250\t0', 3, 'en')).toEqual(ok([0.682, 1.25, 0]));
    expect(said(parseNumbers('1,250\t2,500\t0', 3, 'en'))).toBe(
      '“1,250”: a thousands separator or a decimal comma? Write 1000 or 1.000.',
    );
  });
  it('three.js console output: Vector3 {x, y, z} and Quaternion {_x, _y, _z, _w}, in x, y, z, w order', () => {
    expect(parseNumbers('Vector3 {x: 1, y: 2, z: 3}', 3, 'en')).toEqual(ok([1, 2, 3]));
    expect(parseNumbers('Vector3 {x: 0.5, y: -2, z: 3}', 3, 'fr')).toEqual(ok([0.5, -2, 3]));
    expect(
      parseNumbers(
        'Quaternion {isQuaternion: true, _x: 0, _y: 0, _z: 0.7071, _w: 0.7071, _onChangeCallback: ƒ}',
        4,
        'en',
      ),
    ).toEqual(ok([0, 0, 0.7071, 0.7071]));
    expect(parseNumbers('Quaternion {_x: 0.1, _y: 0.2, _z: 0.3, _w: 0.9}', 4, 'en')).toEqual(ok([0.1, 0.2, 0.3, 0.9]));
    expect(parseNumbers('{w: 1, x: 0, y: 0, z: 0}', 4, 'en')).toEqual(ok([0, 0, 0, 1]));
    expect(parseNumbers('{x: 0,5, y: 1, z: 0}', 3, 'fr')).toEqual(ok([0.5, 1, 0]));
  });
  it('how the text was read shows each token with its sign: -0,14 in English is −0 and 14', () => {
    expect(said(parseNumbers('0,8067, -0,1422', 3, 'en'))).toBe(
      'Expected 3 numbers, got 4: read as 0 | 8067 | −0 | 1422. In English the decimal mark is a point: write 0.3, not 0,3.',
    );
  });
  it('numbers separated both by a bare comma and by spaces are refused: is 10,5 one number or two?', () => {
    expect(said(parseNumbers('10,5 20', 3, 'en'))).toBe(
      '“10,5”: one number or two? The numbers are separated by commas and by spaces, and in English the decimal mark is a point (10.5). Separate them all the same way.',
    );
    expect(parseNumbers('10,5 20', 2, 'fr')).toEqual(ok([10.5, 20]));
    expect(parseNumbers('1,0,0 2', 4, 'fr')).toMatchObject({ ok: false, key: 'input.mixedSeparators' });
    for (const text of ['1,2,3', '1, 2, 3', '1 2 3', '[1,2,3]', '{{1,0,0},{0,1,0},{0,0,1}}'])
      expect(parseMatrix(text, 3, 'en').ok, text).toBe(true);
  });
  it('says when a number is too large to compute with', () => {
    expect(said(parseNumbers('1e999, 0, 0', 3, 'en'))).toBe('Too large to compute with: “1e999”.');
  });
  it('URLs use the English rule whatever the page language: the URL reader passes "en"', () => {
    expect(parseNumbers('10.5,20,30', 3, 'en')).toEqual(ok([10.5, 20, 30]));
  });
  it('reads the site’s own × 10ⁿ, Mathematica’s *^, C’s 1.0f and code around the numbers', () => {
    expect(parseNumbers('1.00 × 10⁶, -2,50 × 10⁻³', 2, 'fr')).toEqual(ok([1e6, -0.0025]));
    expect(parseNumbers('{2.5*^-16, 1., 0}', 3, 'en')).toEqual(ok([2.5e-16, 1, 0]));
    expect(parseNumbers('glm::vec3(1.0f, 0.0f, 0.5f)', 3, 'en')).toEqual(ok([1, 0, 0.5]));
    expect(parseNumbers('new THREE.Quaternion(0, 0, 0.7071, 0.7071)', 4, 'en')).toEqual(ok([0, 0, 0.7071, 0.7071]));
    expect(parseNumbers('np.array([0., 0., 1.], dtype=np.float32)', 3, 'en')).toEqual(ok([0, 0, 1]));
    expect(parseNumbers('Float32Array(3) [1, 2, 3]', 3, 'en')).toEqual(ok([1, 2, 3]));
  });
});

describe('what a field shows reads back as the same numbers', () => {
  const samples = [
    [0.5, -0.25, 1],
    [-0.70710678, 0, 0.70710678, 1e-7],
    [123.456, -180, 0],
    [2.5e20, -3e-9, 1e6],
  ];
  for (const lang of ['en', 'fr'] as const) {
    it(`${lang}: fieldText → parseNumbers`, () => {
      for (const values of samples) {
        const shown = fieldText(values, lang, 4);
        const back = parseNumbers(shown, values.length, lang);
        expect(back.ok, shown).toBe(true);
        if (back.ok) expect(fieldText(back.values, lang, 4)).toBe(shown);
        if (back.ok) back.values.forEach((x, i) => expect(x).toBeCloseTo(values[i]!, 4));
      }
      expect(fieldText([0.5, -1, 0], lang, 4)).toBe(
        lang === 'fr' ? '0,5000 ; -1,0000 ; 0,0000' : '0.5000, -1.0000, 0.0000',
      );
    });
  }
  it('a value that is not 0 is not shown as 0 (1e-300 typed), but the rounding noise of a computation is', () => {
    expect(fieldText([1e-300, 0, 0], 'en', 4)).toBe('1.0000 × 10⁻³⁰⁰, 0.0000, 0.0000');
    expect(fieldText([-2e-5, 0, 1], 'fr', 4)).toBe('-0,00002 ; 0,0000 ; 1,0000'); // shown with the decimals it was written with
    expect(parseNumbers(fieldText([1e-300, 0, 0], 'fr', 4), 3, 'fr')).toEqual(ok([1e-300, 0, 0]));
    expect(parseNumbers(fieldText([-2e-5, 3e-7, 1], 'fr', 4), 3, 'fr')).toEqual(ok([-2e-5, 3e-7, 1]));
    expect(fieldText([Math.cos(Math.PI / 2), -1, 0], 'en', 4)).toBe('0.0000, -1.0000, 0.0000'); // cos 90° = 6 × 10⁻¹⁷
    // a typed 1e-300 beside 1 is held, so it is shown (issue 21, item 17); computed noise is not a short decimal
    expect(fieldText([1e-300, 1, 1], 'en', 4)).toBe('1.0000 × 10⁻³⁰⁰, 1.0000, 1.0000');
    expect(parseNumbers(fieldText([1e-300, 1, 1], 'en', 4), 3, 'en')).toEqual(ok([1e-300, 1, 1]));
    expect(fieldText([2.5e-20, -3, 0], 'fr', 4)).toBe('2,5000 × 10⁻²⁰ ; -3,0000 ; 0,0000');
    expect(fieldText([Math.sin(Math.PI), 2, Math.cos(Math.PI / 2) * Math.sin(1)], 'en', 4)).toBe(
      '0.0000, 2.0000, 0.0000',
    );
  });
});

describe('a matrix: one row, or the whole matrix pasted in any row', () => {
  const I = [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ];
  const RZ90 = [
    [0, -1, 0],
    [1, 0, 0],
    [0, 0, 1],
  ]; // rows
  it('takes one row of 3 or 4 numbers', () => {
    expect(parseMatrix('1, 2, 3', 3, 'en')).toEqual({ ok: true, kind: 'row', values: [1, 2, 3] });
    expect(parseMatrix('(1,5 ; 2 ; −3)', 3, 'fr')).toEqual({ ok: true, kind: 'row', values: [1.5, 2, -3] });
    expect(parseMatrix('[0 0 1 -2.5]', 4, 'en')).toEqual({ ok: true, kind: 'row', values: [0, 0, 1, -2.5] });
  });
  it.each([
    ['nested brackets', '[[0, -1, 0], [1, 0, 0], [0, 0, 1]]'],
    ['MATLAB/Octave', '[0 -1 0; 1 0 0; 0 0 1]'],
    ['MATLAB printed', 'R =\n\n     0    -1     0\n     1     0     0\n     0     0     1\n'],
    ['numpy array(…)', 'array([[ 0., -1.,  0.],\n       [ 1.,  0.,  0.],\n       [ 0.,  0.,  1.]])'],
    ['numpy printed', '[[ 0. -1.  0.]\n [ 1.  0.  0.]\n [ 0.  0.  1.]]'],
    ['Mathematica', '{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}'],
    ['spreadsheet cells', '0\t-1\t0\n1\t0\t0\n0\t0\t1\n'],
    ['one row per line', '0 -1 0\n1 0 0\n0 0 1'],
  ])('%s: rows', (_, text) => {
    for (const lang of ['en', 'fr'] as const) {
      const w = whole(parseMatrix(text, 3, lang));
      expect(w.rows, lang).toEqual(RZ90);
      expect(w).toMatchObject({ order: 'rows', why: 'nested', count: 9 });
    }
  });
  it('French spreadsheet cells with decimal commas', () => {
    expect(whole(parseMatrix('0,6\t-0,8\t0\n0,8\t0,6\t0\n0\t0\t1', 3, 'fr')).rows).toEqual([
      [0.6, -0.8, 0],
      [0.8, 0.6, 0],
      [0, 0, 1],
    ]);
  });
  it('a flat list of 9 is read row by row, as the lecture writes, unless asked otherwise', () => {
    const flat = '[0,1,0,-1,0,0,0,0,1]'; // Rz(90°).elements
    expect(whole(parseMatrix(flat, 3, 'en'))).toMatchObject({
      order: 'rows',
      why: 'lecture',
      rows: mat3.toRows(mat3.transpose(mat3.fromRows(RZ90))),
    });
    expect(whole(parseMatrix(flat, 3, 'fr'))).toMatchObject({ order: 'rows', why: 'lecture' });
    expect(whole(parseMatrix(flat, 3, 'en', 'columns'))).toMatchObject({ order: 'columns', why: 'chosen', rows: RZ90 });
  });
  it.each([
    ['m.elements = [0,1,0,-1,0,0,0,0,1]', '.elements'],
    ['{"elements":[0,1,0,-1,0,0,0,0,1]}', '.elements'],
    ['mat3.fromValues(0, 1, 0, -1, 0, 0, 0, 0, 1)', 'fromValues'],
    ['mat3(0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0)', 'mat3(…)'],
    ['Float32Array(9) [0, 1, 0, -1, 0, 0, 0, 0, 1]', 'Float32Array'],
  ])('names a column-major layout: %s', (text, name) => {
    expect(whole(parseMatrix(text, 3, 'en'))).toMatchObject({ order: 'columns', why: 'named', name, rows: RZ90 });
    expect(whole(parseMatrix(text, 3, 'en', 'rows'))).toMatchObject({ order: 'rows', why: 'chosen' });
  });
  it('three.js set(…) takes rows', () => {
    expect(whole(parseMatrix('new THREE.Matrix3().set(0, -1, 0, 1, 0, 0, 0, 0, 1);', 3, 'en'))).toMatchObject({
      order: 'rows',
      why: 'named',
      name: 'set(…)',
      rows: RZ90,
    });
  });
  it('16 numbers in a 3×3: the upper-left block, in the order used', () => {
    const m4 = [
      [0, -1, 0, 5],
      [1, 0, 0, 6],
      [0, 0, 1, 7],
      [0, 0, 0, 1],
    ];
    const elements = `matrix.elements = [${[0, 1, 2, 3].flatMap((c) => m4.map((row) => row[c])).join(', ')}]`;
    expect(whole(parseMatrix(elements, 3, 'en'))).toMatchObject({ count: 16, order: 'columns', rows: RZ90 });
    expect(whole(parseMatrix(m4.flat().join(' '), 3, 'en'))).toMatchObject({ count: 16, order: 'rows', rows: RZ90 });
    expect(whole(parseMatrix(JSON.stringify(m4), 3, 'en'))).toMatchObject({ count: 16, why: 'nested', rows: RZ90 });
    expect(whole(parseMatrix(m4.flat().join(' '), 4, 'en')).rows).toEqual(m4);
  });
  it('what every readout layout prints reads back as the same matrix, in both languages', () => {
    const rows = [
      [0.5, -0.8660254, 0],
      [0.8660254, 0.5, 0],
      [0, 0, 1],
    ];
    for (const lang of ['en', 'fr'] as const) {
      for (const layout of LAYOUTS) {
        const w = whole(parseMatrix(formatMatrix(rows, layout, lang), 3, lang));
        w.rows.forEach((row, r) => row.forEach((x, c) => expect(x, `${lang} ${layout}`).toBeCloseTo(rows[r]![c]!, 4)));
      }
    }
    expect(whole(parseMatrix(formatMatrix(I, 'glsl', 'en'), 3, 'en')).name).toBe('mat3(…)');
  });
  it('says what is wrong with anything else, and how it was read', () => {
    expect(said(parseMatrix('1, 2', 3, 'en'))).toBe(
      'Expected 3 numbers for a row, or 9 or 16 for a whole matrix; got 2: read as 1 | 2.',
    );
    expect(said(parseMatrix('1 2 3 4 5 6 7 8', 4, 'en'))).toBe(
      'Expected 4 numbers for a row, or a whole matrix: 16 numbers, or 9 (a 3×3: the linear part) or 12 (a 3×4: [R | t]); got 8: read as 1 | 2 | 3 | 4 | 5 | 6 | 7 | 8.',
    );
    expect(said(parseMatrix('1 2 3 4 5 6 7 8 9 10 11 12', 3, 'en'))).toMatch(
      /^Expected 3 numbers for a row, or 9 or 16/,
    ); // a 3×4 has no 3×3 of its own
    const r = parseMatrix('1, x, 3', 3, 'en');
    expect(r.ok === false && r.key).toBe('input.invalidNumber');
    const html = parseMatrix('<b>1</b>, 2, 3', 3, 'en');
    expect(html.ok === false && html.key).toBe('input.invalidNumber');
  });
});

describe('an angle typed in a slider field', () => {
  const deg = (text: string, lang: Lang, unit: 'deg' | 'rad') => {
    const r = parseAngle(text, lang, unit);
    return r.ok ? r.deg : translator(lang)(r.key, r.vars);
  };
  it('degrees: any finite number, a decimal comma in French, an optional °', () => {
    expect(deg('720', 'en', 'deg')).toBe(720);
    expect(deg('-12.5', 'en', 'deg')).toBe(-12.5);
    expect(deg('−12,5', 'fr', 'deg')).toBe(-12.5);
    expect(deg('45°', 'en', 'deg')).toBe(45);
    expect(deg('1e999', 'en', 'deg')).toBe('Too large to compute with: “1e999”.');
    expect(deg('12,5', 'en', 'deg')).toBe(
      'Expected one number, got 2: read as 12 | 5. In English the decimal mark is a point: write 0.3, not 0,3.',
    );
    expect(deg('12 5', 'en', 'deg')).toBe('Expected one number, got 2: read as 12 | 5.');
  });
  it('an empty angle field asks for a number, as every field does', () => {
    expect(deg('', 'en', 'deg')).toBe('Empty: type a number.');
    expect(deg('  ', 'fr', 'rad')).toBe(translator('fr')('input.emptyOne', {}));
  });
  it('radians: a number times an optional pi or π over an optional integer', () => {
    expect(deg('1.5708', 'en', 'rad')).toBeCloseTo(90.0002, 4);
    expect(deg('1,5708', 'fr', 'rad')).toBeCloseTo(90.0002, 4);
    expect(deg('pi/2', 'en', 'rad')).toBeCloseTo(90, 12);
    expect(deg('π/4', 'en', 'rad')).toBeCloseTo(45, 12);
    expect(deg('-pi', 'en', 'rad')).toBeCloseTo(-180, 12);
    expect(deg('3pi/4', 'en', 'rad')).toBeCloseTo(135, 12);
    expect(deg('2 * π', 'en', 'rad')).toBeCloseTo(360, 12);
    expect(deg('0.5 rad', 'en', 'rad')).toBeCloseTo(28.6479, 4);
    expect(deg('pi/0', 'en', 'rad')).toBe('Not an angle in radians: “pi/0”. Type e.g. 1.5708, pi/2 or -π/4.');
    expect(deg('alert(1)', 'en', 'rad')).toBe('Not an angle in radians: “alert(1)”. Type e.g. 1.5708, pi/2 or -π/4.');
    expect(deg('pi pi', 'en', 'rad')).toMatch(/^Not an angle in radians/);
  });
  it('a degree field says what π means in degrees, and a radian field what ° means in radians', () => {
    expect(deg('pi/2', 'en', 'deg')).toBe('This field takes degrees: pi/2 rad is 90°.');
    expect(deg('π/2', 'fr', 'deg')).toBe('Ce champ attend des degrés : π/2 rad, c’est 90°.');
    expect(deg('1.5 rad', 'en', 'deg')).toBe('This field takes degrees: 1.5 rad is 85.943669°.');
    expect(deg('90°', 'en', 'rad')).toBe('This field takes radians: 90° is 1.570796 rad.');
  });
  it('convert: an angle marked with the other unit is taken, converted; a bare pi in degrees is still asked about', () => {
    const conv = (text: string, unit: 'deg' | 'rad', lang: Lang = 'en') => {
      const r = parseAngle(text, lang, unit, true);
      return r.ok ? r.deg : translator(lang)(r.key, r.vars);
    };
    expect(conv('1.5708 rad', 'deg')).toBeCloseTo(90.0002, 4);
    expect(conv('pi/2 rad', 'deg')).toBeCloseTo(90, 12);
    expect(conv('1,5708rad', 'deg', 'fr')).toBeCloseTo(90.0002, 4);
    expect(conv('90 deg', 'deg')).toBe(90);
    expect(conv('90°', 'rad')).toBe(90);
    expect(conv('pi/2', 'deg')).toBe('This field takes degrees: pi/2 rad is 90°.');
  });
  it('what an angle field shows reads back as the same angle', () => {
    for (const lang of ['en', 'fr'] as const) {
      expect(deg(fieldText([-35], lang, 2), lang, 'deg')).toBe(-35);
      expect(deg(fieldText([(-35 * Math.PI) / 180], lang, 4), lang, 'rad')).toBeCloseTo(-35, 2);
    }
  });
});

describe('matrix readout layouts', () => {
  const rows = [
    [1, 2, 3],
    [4, 5, 6],
    [7, 8, 9],
  ];
  it('three.js set() takes rows; .elements, gl-matrix and GLSL are column-major', () => {
    expect(formatMatrix(rows, 'threeSet', 'en')).toBe(
      'new THREE.Matrix3().set(\n  1, 2, 3,\n  4, 5, 6,\n  7, 8, 9\n);',
    );
    expect(formatMatrix(rows, 'threeElements', 'en')).toContain('  1, 4, 7,\n  2, 5, 8,\n  3, 6, 9');
    expect(formatMatrix(rows, 'gl', 'en')).toBe('mat3.fromValues(\n  1, 4, 7,\n  2, 5, 8,\n  3, 6, 9\n);');
    expect(
      formatMatrix(
        [
          [0.5, -1, 0],
          [0, 1, 0],
          [0, 0, 1],
        ],
        'glsl',
        'en',
      ),
    ).toBe('mat3(\n  0.5, 0.0, 0.0,\n  -1.0, 1.0, 0.0,\n  0.0, 0.0, 1.0\n)');
    expect(formatMatrix(rows, 'lecture', 'fr').split('\n')[0]).toBe('│ 1,0000  2,0000  3,0000 │');
  });
  it('the set() label and its explanation follow the size', () => {
    for (const lang of ['en', 'fr'] as const) {
      const t = translator(lang);
      expect(t('readout.threeSet', { n: 3, count: 9 })).toBe('three.js Matrix3.set(…)');
      expect(t('readout.threeSetWhy', { n: 3, count: 9 })).toContain(' 9 ');
      expect(t('readout.glslWhy', { n: 4, count: 16 })).toContain('mat4(…)');
    }
  });
});

describe('pasting and typing (item 19)', () => {
  it.each([
    ['1,,2,3', 'en', '1', '2'],
    ['1, , 2, 3', 'en', '1', '2'],
    ['0, 0,, 1', 'en', '0', '1'],
    ['1 ; ; 2 ; 3', 'fr', '1', '2'],
    ['1,5 ; 2,,3 ; 4', 'fr', '2', '3'],
  ] as const)('an empty entry is refused, said where: %j', (text, lang, before, after) => {
    const r = parseNumbers(text, 3, lang);
    expect(r.ok === false && r.key).toBe('input.emptyEntry');
    expect(r.ok === false && r.vars).toMatchObject({ before, after });
    expect(parseNumbers(text, 4, lang).ok).toBe(false); // never (1, 2, 3) silently
  });
  it('says it in words, quoting the text', () => {
    expect(said(parseNumbers('1,,2,3', 4, 'en'))).toBe(
      'A number is missing between 1 and 2 in “1,,2,3”: type it, or remove a separator.',
    );
    expect(said(parseNumbers('1 ; ; 2 ; 3', 4, 'fr'), 'fr')).toBe(
      'Il manque un nombre entre 1 et 2 dans « 1 ; ; 2 ; 3 » : tapez-le, ou retirez un séparateur.',
    );
  });
  it('one separator, a trailing comma or blank lines are still fine', () => {
    expect(parseNumbers('[1, 2, 3,]', 3, 'en')).toEqual(ok([1, 2, 3]));
    expect(parseNumbers('1, 2 ; 3', 3, 'en')).toEqual(ok([1, 2, 3]));
    expect(whole(parseMatrix('1 0 0\n\n0 1 0\n\n0 0 1\n', 3, 'en')).rows).toEqual([
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
    ]);
  });
  it('JSON with quoted keys and three.js console lines, components by name, in x, y, z, w order', () => {
    expect(parseNumbers('{"w":1,"x":0,"y":0.5,"z":-2}', 4, 'en')).toEqual(ok([0, 0.5, -2, 1]));
    expect(parseNumbers("{'x': 1, 'y': 2, 'z': 3}", 3, 'fr')).toEqual(ok([1, 2, 3]));
    expect(parseNumbers('{ "x": 1e-7, "y": 0, "z": 1 }', 3, 'en')).toEqual(ok([1e-7, 0, 1]));
    expect(parseNumbers('_x: 0, _y: 0.7071, _z: 0, _w: 0.7071', 4, 'en')).toEqual(ok([0, 0.7071, 0, 0.7071]));
    expect(parseNumbers('_x: 0 ; _y: 0 ; _z: 0.7071 ; _w: 0.7071', 4, 'en')).toEqual(ok([0, 0, 0.7071, 0.7071])); // an expanded object's lines, pasted
    expect(parseNumbers('Quaternion {"_w": 1, "_x": 0, "_y": 0, "_z": 0}', 4, 'en')).toEqual(ok([0, 0, 0, 1]));
    expect(parseNumbers('{"x": 1, "y": 2}', 3, 'en').ok).toBe(false); // two components for three: said, not filled
  });
  it('a 3×3 pasted into a 4×4 row is its linear part, a 3×4 its [R | t]; the rest is the identity’s', () => {
    expect(whole(parseMatrix('[[0, -1, 0], [1, 0, 0], [0, 0, 1]]', 4, 'en'))).toMatchObject({
      rows: [
        [0, -1, 0, 0],
        [1, 0, 0, 0],
        [0, 0, 1, 0],
        [0, 0, 0, 1],
      ],
      count: 9,
      why: 'nested',
    });
    expect(whole(parseMatrix('[[1, 0, 0, 5], [0, 1, 0, 6], [0, 0, 1, 7]]', 4, 'en'))).toMatchObject({
      rows: [
        [1, 0, 0, 5],
        [0, 1, 0, 6],
        [0, 0, 1, 7],
        [0, 0, 0, 1],
      ],
      count: 12,
      why: 'nested',
    });
    expect(whole(parseMatrix('1 2 3 4 5 6 7 8 9 10 11 12', 4, 'en')).rows).toEqual([
      [1, 2, 3, 4],
      [5, 6, 7, 8],
      [9, 10, 11, 12],
      [0, 0, 0, 1],
    ]);
    // named column-major: 4 columns of 3
    expect(whole(parseMatrix('mat3(1, 2, 3, 4, 5, 6, 7, 8, 9)', 4, 'en')).rows).toEqual([
      [1, 4, 7, 0],
      [2, 5, 8, 0],
      [3, 6, 9, 0],
      [0, 0, 0, 1],
    ]);
    expect(whole(parseMatrix('1 2 3 4 5 6 7 8 9 10 11 12', 4, 'en', 'columns')).rows).toEqual([
      [1, 4, 7, 10],
      [2, 5, 8, 11],
      [3, 6, 9, 12],
      [0, 0, 0, 1],
    ]);
  });
});

describe('a field shows a held value with the decimals it was written with (issue 21, item 17)', () => {
  it('12.345 in a 1-decimal field is 12.345; a computed 29.999999999999996 is 30.0', () => {
    expect(fieldText([12.345, -5, 7], 'en', 1)).toBe('12.345, -5.0, 7.0');
    expect(fieldText([29.999999999999996, 0.1 + 0.2, 1], 'en', 1)).toBe('30.0, 0.3, 1.0');
    expect(fieldText([1.23456, 2, 3], 'fr', 4)).toBe('1,23456 ; 2,0000 ; 3,0000');
    expect(parseNumbers(fieldText([12.345, 0.123456789, -3], 'en', 1), 3, 'en')).toEqual(ok([12.345, 0.123456789, -3]));
  });
});
