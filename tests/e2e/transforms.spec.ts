/** The transforms page: TR vs RT, the pivot, the barycenter, the inverse; s refused at 0; the GLSL constructor compiled for real. */
import { test, expect, formulasTypeset, showState } from './fixtures';

test.describe('transforms', () => {
  test('TR vs RT: the steps one factor at a time, the two blocks live, the code built both ways', async ({ page }) => {
    await page.goto('transforms/?lang=en&t=0.25');
    await expect(
      page.getByRole('status').filter({
        hasText:
          'Step 1 of 2: the right factors act first. In M₁ = TR, R turns it by 60.0° about the origin; in M₂ = RT, T moves it by t = (2.000, 0.000, 0.000).',
      }),
    ).toBeVisible();
    await page.getByRole('slider', { name: 't' }).fill('0.75');
    await expect(page.getByRole('status').filter({ hasText: 'Step 2 of 2: then the left factors.' })).toContainText(
      'the teapot swings along an arc about R’s axis through the origin',
    );
    await expect(page.getByText('RT sends the teapot’s origin to Rt = (1.000, 1.732, 0.000), not to t')).toBeVisible();
    await expect(
      page.getByRole('figure').filter({ hasText: 'three.js: multiply and premultiply' }).locator('pre'),
    ).toContainText('const RT = T.clone().premultiply(R); // R·T = M₂');
    await page.getByRole('textbox', { name: 'Translation t' }).fill('0, 1, 0');
    await page.getByRole('textbox', { name: 'Translation t' }).press('Enter');
    await expect(page).toHaveURL(/trans=0,1,0&/);
    await expect(page.getByText('RT sends the teapot’s origin to Rt = (−0.866, 0.500, 0.000), not to t')).toBeVisible();
  });

  test('the mode switch: each mode its heading, its fields, its numbers and its URL', async ({
    page,
    consoleErrors,
  }) => {
    await page.goto('transforms/?lang=en');
    const modes = page.getByRole('group', { name: 'What to show' });
    await modes.getByRole('button', { name: 'About p₀' }).click();
    await expect(modes.getByRole('button', { name: 'About p₀' })).toHaveAttribute('aria-pressed', 'true');
    await expect(modes.getByRole('button', { name: 'TR vs RT' })).toHaveAttribute('aria-pressed', 'false');
    await expect(page.getByRole('heading', { level: 2, name: 'Rotation about a point p₀' })).toBeVisible();
    await expect(page.getByRole('textbox', { name: 'Pivot p₀' })).toBeVisible();
    await expect(page.getByRole('textbox', { name: 'Translation t' })).toBeHidden();
    await expect(page).toHaveURL(/mode=pivot&conv=XYZ&euler=0,0,60&p0=1\.5,1,0&t=1/);
    await expect(page.getByText('Check: M p₀ = (1.5000, 1.0000, 0.0000) = p₀')).toBeVisible();
    await expect(
      page.getByText(
        'R alone turns about the origin: it would carry p₀ along the dashed arc to R p₀ = (−0.116, 1.799, 0.000)',
      ),
    ).toBeVisible();

    await modes.getByRole('button', { name: 'About the barycenter' }).click();
    await expect(
      page.getByRole('heading', { level: 2, name: 'Rotation about the barycenter of a mesh' }),
    ).toBeVisible();
    await expect(page.getByText(/^The teapot’s N = \d+ vertices pᵢ/)).toBeVisible();
    await expect(page.getByText(/p̄ and the box centre are 0\.06\d\d apart/)).toBeVisible();

    await modes.getByRole('button', { name: 'Inverse of sR + t' }).click();
    await expect(page.getByRole('heading', { level: 2, name: 'The inverse of M = [sR t; 0 1]' })).toBeVisible();
    await expect(page).toHaveURL(/mode=inverse&.*&s=0\.5&/);
    await expect(page.getByText('det M = s³ = 0.1250 (s = 0.500): M has an inverse for every s ≠ 0.')).toBeVisible();
    await expect(page.getByText(/^M M⁻¹ = I: largest difference/)).toBeVisible();
    expect(consoleErrors).toEqual([]);
  });

  test('s = 0 is refused at the field (no inverse), the last s kept; a negative s is a point reflection, said so', async ({
    page,
    consoleErrors,
  }) => {
    await page.goto('transforms/?lang=en&mode=inverse&s=2');
    const s = page.getByRole('textbox', { name: 'Scale s' });
    await s.fill('0');
    await s.press('Enter');
    await expect(
      page.getByText(
        's = 0 squashes everything onto the point t: M has no inverse (det M = s³ = 0). The last s is kept.',
      ),
    ).toBeVisible();
    await expect(s).toHaveAttribute('aria-invalid', 'true');
    await page.waitForTimeout(300);
    await expect(page).toHaveURL(/&s=2&/);
    await s.fill('-1.5');
    await s.press('Enter');
    await expect(page).toHaveURL(/&s=-1\.5&/);
    await expect(page.getByText('s = −1.500 < 0, so det M = −3.3750 < 0')).toBeVisible();
    await page.goto('transforms/?lang=fr&mode=inverse&s=0');
    await expect(page.locator('.notice')).toContainText(
      'Paramètre d’URL « s » ignoré : s = 0 n’a pas d’inverse (det M = s³ = 0)',
    );
    expect(consoleErrors).toEqual([]);
  });

  test('the GLSL constructor the page prints, compiled in a WebGL2 shader: M * vec4(p, 1.0) is the page’s own M p', async ({
    page,
  }) => {
    await page.goto('transforms/?lang=en&mode=inverse&conv=ZXZ&euler=-123.45,40,-67.89&trans=1.5,-2,0.5&s=-1.5');
    const storage = page.getByRole('region', { name: 'One matrix, handed to three.js, gl-matrix and GLSL' });
    const code = storage.locator('.readout pre');
    const lecture = (await code.innerText()).split('\n').map((line) =>
      line
        .replace(/[│]/g, '')
        .trim()
        .split(/\s+/)
        .map((x) => Number(x.replace('−', '-'))),
    );
    expect(lecture).toHaveLength(4);
    await storage.getByRole('button', { name: 'GLSL constructor', exact: true }).click();
    await expect(code).toContainText('mat4(');
    const glsl = await code.innerText();
    const p = [0.3, -1.2, 2.5];
    const expected = lecture.slice(0, 3).map((row) => row[0]! * p[0]! + row[1]! * p[1]! + row[2]! * p[2]! + row[3]!);
    const pixel = await page.evaluate(
      ({ glsl, p, expected }) => {
        const canvas = document.createElement('canvas');
        canvas.width = canvas.height = 1;
        const gl = canvas.getContext('webgl2')!;
        const shader = (type: number, source: string) => {
          const s = gl.createShader(type)!;
          gl.shaderSource(s, source);
          gl.compileShader(s);
          if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s) ?? 'compile');
          return s;
        };
        const program = gl.createProgram()!;
        gl.attachShader(
          program,
          shader(
            gl.VERTEX_SHADER,
            '#version 300 es\nvoid main() { gl_Position = vec4(0.0, 0.0, 0.0, 1.0); gl_PointSize = 4.0; }',
          ),
        );
        gl.attachShader(
          program,
          shader(
            gl.FRAGMENT_SHADER,
            `#version 300 es
precision highp float;
out vec4 colour;
void main() {
  mat4 M = ${glsl};
  vec4 r = M * vec4(${p.map((x) => x.toFixed(6)).join(', ')}, 1.0);
  vec3 expected = vec3(${expected.map((x) => x.toFixed(6)).join(', ')});
  bool ok = all(lessThan(abs(r.xyz - expected), vec3(1e-3))) && abs(r.w - 1.0) < 1e-6;
  colour = ok ? vec4(0.0, 1.0, 0.0, 1.0) : vec4(1.0, 0.0, 0.0, 1.0);
}`,
          ),
        );
        gl.linkProgram(program);
        gl.useProgram(program);
        gl.clearColor(0, 0, 1, 1);
        gl.clear(gl.COLOR_BUFFER_BIT);
        gl.drawArrays(gl.POINTS, 0, 1);
        const out = new Uint8Array(4);
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out);
        return Array.from(out);
      },
      { glsl, p, expected },
    );
    expect(pixel).toEqual([0, 255, 0, 255]);
  });

  test('Play runs the steps to the end: the pivot comes back, M p₀ = p₀', async ({ page }) => {
    await page.goto('transforms/?lang=en&mode=pivot&t=0');
    await expect(
      page.getByRole('status').filter({ hasText: 'Step 1 of 3: T(−p₀) brings p₀ to the origin' }),
    ).toBeVisible();
    await page.getByRole('button', { name: 'Play the steps' }).click();
    await expect(page.getByRole('textbox', { name: 't, value' })).toHaveValue('1.00', { timeout: 10_000 });
    await expect(page.getByRole('status').filter({ hasText: 'Done. The teapot has turned about p₀' })).toBeVisible();
  });
  test('TR = RT when Rt = t: said, and why; otherwise t swings on a circle about R’s axis, of the radius derive gives', async ({
    page,
  }) => {
    const cases = [
      ['euler=0,0,90&trans=0,0,2', 't lies on the axis of R, n = (0.000, 0.000, 1.000): the turn leaves t where it is'],
      ['euler=0,0,90&trans=0,0,0', 't = 0: there is no move'],
      ['euler=0,0,0&trans=1,2,3', 'R = I: there is no turn'],
    ] as const;
    for (const [state, why] of cases) {
      await page.goto(`transforms/?lang=en&mode=order&${state}&t=1`);
      await expect(page.getByRole('heading', { level: 2, name: 'Here TR = RT' })).toBeVisible();
      await expect(page.getByText(`Here TR = RT: ${why}`)).toBeVisible();
      await expect(
        page.getByRole('status').filter({ hasText: 'M₁ = TR and M₂ = RT end at the same place.' }),
      ).toContainText(why);
      await expect(page.getByText(/TR is not RT|not at t|not to t|along the arc/)).toHaveCount(0);
    }
    await page.goto('transforms/?lang=en&mode=order&conv=ZYX&euler=30,45,60&trans=1,2,3');
    await expect(page.getByRole('heading', { level: 2, name: 'TR is not RT' })).toBeVisible();
    const note = page.getByText(/^RT sends the teapot’s origin to Rt/);
    await expect(note).toContainText('R turns t by 69.4° about its axis n = (');
    await expect(note).toContainText('of radius ‖t − (t·n) n‖ = 2.954');
    await expect(note).toContainText('‖Rt − t‖ = 3.362');
  });

  const LECTURE_SHEET =
    'rotate-about-point,rotate-about-barycenter,inverse-srt,rotate-about-point-expr,rotate-about-barycenter-expr,inverse-srt-expr';
  test('the exercises card links the sheet of the lecture’s three exercises, which opens them in order', async ({
    page,
  }) => {
    for (const lang of ['en', 'fr'] as const) {
      await page.goto(`transforms/?lang=${lang}`);
      const card = page.getByRole('region', {
        name: lang === 'en' ? 'The lecture’s exercises' : 'Les exercices du cours',
      });
      await card
        .getByRole('link', {
          name: lang === 'en' ? 'the sheet of these three exercises' : 'la feuille de ces trois exercices',
        })
        .click();
      await expect(page).toHaveURL(new RegExp(`exercises/\\?sheet=${LECTURE_SHEET}&.*lang=${lang}`));
      await expect(page.locator('.ex-card h2')).toHaveCount(6);
      await expect(page.locator('.ex-card h2').first()).toContainText(
        lang === 'en' ? 'Rotate about a point' : 'Rotation autour d’un point',
      );
    }
  });

  test('at 1024×640 and 1280×800 the steps card shows its formulas whole, without its own scroll bar, even at the page’s end', async ({
    page,
  }) => {
    test.slow(); // ten states at two sizes, on a busy 2-core machine
    const sizes = [
      [1024, 640],
      [1280, 800],
    ] as const;
    const states = [
      'mode=order',
      'mode=order&euler=0,0,90&trans=0,0,2&t=0.75',
      'mode=pivot&t=0.3',
      'mode=barycenter',
      'mode=inverse&s=-1.5&t=0.5',
    ];
    // one load per language (at the first size in English, the second in French), each other state shown as Back
    // shows it and each size reached by a resize
    for (const [k, lang] of (['en', 'fr'] as const).entries()) {
      for (const [j, state] of states.entries()) {
        if (j === 0) {
          await page.setViewportSize({ width: sizes[k]![0], height: sizes[k]![1] });
          await page.goto(`transforms/?lang=${lang}&${state}`);
        } else await showState(page, `lang=${lang}&${state}`);
        for (const [width, height] of j === 0 ? [sizes[k]!, sizes[1 - k]!] : sizes) {
          await page.setViewportSize({ width, height });
          await page.evaluate(() => document.fonts.ready);
          await formulasTypeset(page);
          const card = page.locator('.stage > .card');
          await expect(card.locator('.katex').first()).toBeVisible();
          // the stage sticks under the top of the window: scrolled down (to the end), all of the card is in sight
          for (const y of ['innerHeight', 'scrollHeight'] as const) {
            await page.evaluate(
              (to) =>
                window.scrollTo(0, to === 'innerHeight' ? window.innerHeight : document.documentElement.scrollHeight),
              y,
            );
            const fit = await card.evaluate((el) => ({
              scroll: el.scrollHeight - el.clientHeight,
              top: el.getBoundingClientRect().top,
              bottom: el.getBoundingClientRect().bottom,
              window: window.innerHeight,
            }));
            expect(fit.scroll, `${width}×${height} ${lang} ${state}`).toBeLessThanOrEqual(1);
            expect(fit.bottom, `${width}×${height} ${lang} ${state} scrolled by ${y}`).toBeLessThanOrEqual(fit.window);
            expect(fit.top).toBeGreaterThanOrEqual(0);
          }
        }
      }
    }
  });

  test('the labels in the view do not overlap one another nor the Reset view button', async ({ page }) => {
    test.slow(); // four loads, 24 states and sizes, on a busy 2-core machine
    const clashes = () =>
      page.locator('.viewport').evaluate((viewport) => {
        const boxes = [...viewport.querySelectorAll<HTMLElement>('.axis-label')]
          .filter((el) => el.offsetParent !== null && getComputedStyle(el).display !== 'none' && el.textContent !== '')
          .map((el) => ({ text: el.textContent!, r: el.getBoundingClientRect() }));
        const button = [...viewport.querySelectorAll('button')].map((b) => ({
          text: b.textContent!,
          r: b.getBoundingClientRect(),
        }));
        const meet = (a: DOMRect, b: DOMRect) =>
          a.width > 0 && b.width > 0 && a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
        const out: string[] = [];
        boxes.forEach((a, i) =>
          [...boxes.slice(i + 1), ...button].forEach((b) => meet(a.r, b.r) && out.push(`${a.text} / ${b.text}`)),
        );
        return out;
      });
    /** After `change`, the view drawn again (it writes its arrows' tips at each frame), then its labels clear. */
    const drawnClear = async (what: string, change: () => Promise<unknown>) => {
      const view = page.locator('.viewport');
      if ((await view.count()) > 0) await view.evaluate((el) => delete el.dataset.arrowTips);
      await change();
      await expect(page.locator('.viewport canvas')).toBeVisible();
      await expect(view).toHaveAttribute('data-arrow-tips');
      await expect.poll(clashes, { message: what }).toEqual([]);
    };
    const modes = ['order', 'pivot', 'barycenter', 'inverse'];
    // the page at 1280×800 then 1024×640, each mode shown as Back shows it; the compact embed (1024×576) a load apart
    for (const [extra, sizes] of [
      [
        '',
        [
          [1280, 800],
          [1024, 640],
        ],
      ],
      ['&embed=1&panels=compact', [[1024, 576]]],
    ] as const) {
      for (const lang of ['en', 'fr'] as const) {
        for (const [j, mode] of modes.entries()) {
          for (const [i, [width, height]] of sizes.entries()) {
            const what = `${width}×${height}${extra} ${lang} ${mode}`;
            if (i === 0 && j === 0) {
              await page.setViewportSize({ width, height });
              await drawnClear(what, () => page.goto(`transforms/?lang=${lang}&mode=${mode}${extra}`));
            } else if (i === 0) await drawnClear(what, () => showState(page, `lang=${lang}&mode=${mode}${extra}`));
            else await drawnClear(what, () => page.setViewportSize({ width, height }));
          }
          // the next mode at the first size again
          if (sizes.length > 1 && j < modes.length - 1)
            await page.setViewportSize({ width: sizes[0]![0], height: sizes[0]![1] });
        }
      }
    }
  });

  test('smaller things: a tiny det M in scientific form, trans in pivot mode ignored with a notice, French code comments', async ({
    page,
  }) => {
    await page.goto('transforms/?lang=en&mode=inverse&s=0.01');
    await expect(
      page.getByText('det M = s³ = 1.0000 × 10⁻⁶ (s = 0.010): M has an inverse for every s ≠ 0.'),
    ).toBeVisible();
    await page.goto('transforms/?lang=en&mode=pivot&trans=1,2,3');
    await expect(page.locator('.notice')).toContainText(
      'Ignored URL parameter “trans”: not used in this mode (only mode=order, barycenter, inverse)',
    );
    await page.goto('transforms/?lang=fr&mode=pivot');
    const code = page.getByRole('figure').filter({ hasText: 'three.js : multiply et premultiply' }).locator('pre');
    await expect(code).toContainText('// T(p₀)·R·T(−p₀), écrit comme se lit la formule');
    await expect(code).not.toContainText(/the |numerically/);
  });

  test('issue 21: p₀ on R’s axis is said fixed, M = R (no “≠”, no arc); the XYZ/xyz choice is explained; the view’s label has no double period', async ({
    page,
    consoleErrors,
  }) => {
    await page.goto('transforms/?lang=en&mode=pivot&euler=0,0,60&p0=0,0,5');
    const card = page.getByRole('region', { name: 'Rotation about a point p₀' });
    await expect(card).toContainText(
      'p₀ lies on the axis of R, n = (0.000, 0.000, 1.000): R alone leaves it where it is, R p₀ = p₀, so p₀ − R p₀ = 0 and M = R.',
    );
    await expect(card.locator('.katex-html')).not.toContainText(['≠']);
    await expect(card).not.toContainText('away');
    await expect(page.getByText('XYZ (upper case) is intrinsic')).toContainText('xyz (lower case) is extrinsic');
    await page.goto('transforms/?lang=en&mode=order');
    const label = page.locator('.viewport canvas');
    await expect(label).toHaveAttribute('aria-label', /not at t\. Drag to look around/);
    expect(await label.getAttribute('aria-label')).not.toContain('..');
    await page.goto('transforms/?lang=en&mode=order&euler=0,0,0.0001&trans=1,0,0');
    await expect(
      page.getByText(
        /^RT sends the teapot’s origin to Rt = \(1\.000000, 0\.000002, 0\.000000\), not to t: R turns t by 0\.0001°/,
      ),
    ).toBeVisible();
    expect(consoleErrors).toEqual([]);
  });

  test('issue 21, item 20: a host’s set-state {mode: pivot, p0, euler, conv} is taken, and no parameter it did not send is answered', async ({
    page,
  }) => {
    await page.route('**/host.html', (route) =>
      route.fulfill({
        contentType: 'text/html',
        body: `<!doctype html><html lang="en"><title>host</title><body>
        <iframe id="demo" src="/transforms/?lang=en&embed=1&mode=inverse&trans=1,2,3&s=2" title="demo" style="width:1000px;height:700px;border:0"></iframe>
        <script>window.received = []; addEventListener('message', (e) => window.received.push(e.data));</script></body></html>`,
      }),
    );
    await page.goto('host.html');
    const frame = page.frameLocator('#demo');
    await expect(frame.getByRole('heading', { level: 2, name: 'The inverse of M = [sR t; 0 1]' })).toBeVisible();
    const post = (state: Record<string, unknown>) =>
      page.evaluate(
        (s) =>
          (document.getElementById('demo') as HTMLIFrameElement).contentWindow!.postMessage(
            { type: 'rotations:set-state', state: s },
            '*',
          ),
        state,
      );
    const received = () =>
      page.evaluate(
        () =>
          (
            window as unknown as {
              received: { type: string; state?: Record<string, string>; ignored?: { name: string }[] }[];
            }
          ).received,
      );
    await post({ mode: 'pivot', p0: [0, 0, 5], euler: [0, 0, 60], conv: 'XYZ' });
    await expect(frame.getByRole('heading', { level: 2, name: 'Rotation about a point p₀' })).toBeVisible();
    await expect
      .poll(async () => (await received()).filter((m) => m.type === 'rotations:state').at(-1)?.state?.p0)
      .toBe('0,0,5');
    // a parameter it did send and the mode does not use is answered, and only that one
    await post({ trans: '4,5,6' });
    await expect
      .poll(async () =>
        (await received()).filter((m) => m.type === 'rotations:error').map((m) => m.ignored!.map((i) => i.name)),
      )
      .toEqual([['trans']]);
  });
});
