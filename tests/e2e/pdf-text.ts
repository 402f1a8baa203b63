/**
 * The text of a PDF, page by page, as Chromium's `page.pdf()` writes it: the content streams inflated
 * (node:zlib) and their strings decoded through each font's ToUnicode CMap. Enough for the handouts'
 * tests (what is printed on which page), not a general PDF reader.
 */
import { inflateSync } from 'node:zlib';

interface PdfObject {
  readonly dict: string;
  readonly stream: Buffer | null;
}

/** Every `n 0 obj … endobj` of the file, its dictionary as text and its stream inflated. */
function objects(pdf: Buffer): Map<number, PdfObject> {
  const text = pdf.toString('latin1');
  const found = new Map<number, PdfObject>();
  const start = /(\d+) 0 obj\b/g;
  for (let m = start.exec(text); m; m = start.exec(text)) {
    const end = text.indexOf('endobj', m.index);
    const body = text.slice(m.index + m[0].length, end);
    const streamAt = body.search(/stream\r?\n/);
    let stream: Buffer | null = null;
    let dict = body;
    if (streamAt >= 0) {
      dict = body.slice(0, streamAt);
      const from = m.index + m[0].length + streamAt + body.slice(streamAt).indexOf('\n') + 1;
      const length = /\/Length (\d+)(?! \d+ R)/.exec(dict);
      const to = length ? from + Number(length[1]) : text.indexOf('endstream', from);
      const raw = pdf.subarray(from, to);
      stream = /\/FlateDecode/.test(dict) ? inflateSync(raw) : raw;
    }
    found.set(Number(m[1]), { dict, stream });
    start.lastIndex = end;
  }
  return found;
}

const ref = (dict: string, key: string): number | null => {
  const m = new RegExp(`/${key}\\s+(\\d+) 0 R`).exec(dict);
  return m ? Number(m[1]) : null;
};

/** A ToUnicode CMap: each code (as hex) to its text. */
function cmap(stream: string): Map<string, string> {
  const map = new Map<string, string>();
  const utf16 = (hex: string) => String.fromCharCode(...(hex.match(/.{4}/g) ?? []).map((unit) => parseInt(unit, 16)));
  for (const block of stream.matchAll(/beginbfchar([\s\S]*?)endbfchar/g))
    for (const [, code, text] of block[1]!.matchAll(/<([0-9a-fA-F]+)>\s*<([0-9a-fA-F]+)>/g))
      map.set(code!.toLowerCase(), utf16(text!));
  for (const block of stream.matchAll(/beginbfrange([\s\S]*?)endbfrange/g))
    for (const [, lo, hi, rest] of block[1]!.matchAll(
      /<([0-9a-fA-F]+)>\s*<([0-9a-fA-F]+)>\s*(<[0-9a-fA-F]+>|\[[^\]]*\])/g,
    )) {
      const [from, to, width] = [parseInt(lo!, 16), parseInt(hi!, 16), lo!.length];
      const list = rest!.startsWith('[') ? [...rest!.matchAll(/<([0-9a-fA-F]+)>/g)].map((t) => t[1]!) : null;
      const first = list ? 0 : parseInt(rest!.slice(1, -1), 16);
      for (let code = from; code <= to; code++) {
        const key = code.toString(16).padStart(width, '0');
        map.set(key, list ? utf16(list[code - from] ?? '') : String.fromCodePoint(first + code - from));
      }
    }
  return map;
}

/** A page's fonts by resource name (/F1 …), each as its CMap and its code width in hex digits. */
function pageFonts(all: Map<number, PdfObject>, page: PdfObject) {
  const resourcesRef = ref(page.dict, 'Resources');
  const resources = resourcesRef !== null ? all.get(resourcesRef)!.dict : page.dict;
  const fontDictRef = ref(resources, 'Font');
  const fontDict =
    fontDictRef !== null ? all.get(fontDictRef)!.dict : (/\/Font\s*<<([\s\S]*?)>>/.exec(resources)?.[1] ?? '');
  const fonts = new Map<string, { map: Map<string, string>; digits: number }>();
  for (const [, name, id] of fontDict.matchAll(/\/([^\s/<>]+)\s+(\d+) 0 R/g)) {
    const font = all.get(Number(id))!;
    const toUnicode = ref(font.dict, 'ToUnicode');
    const map = toUnicode !== null ? cmap(all.get(toUnicode)!.stream!.toString('latin1')) : new Map<string, string>();
    fonts.set(name!, { map, digits: /\/Type0/.test(font.dict) ? 4 : 2 });
  }
  return fonts;
}

/** A literal string's bytes as hex (its escapes undone). */
function literalHex(s: string): string {
  const unescaped = s.replace(/\\([nrtbf()\\]|[0-7]{1,3})/g, (_, e: string) =>
    /^[0-7]/.test(e) ? String.fromCharCode(parseInt(e, 8)) : ({ n: '\n', r: '\r', t: '\t', b: '\b', f: '\f' }[e] ?? e),
  );
  return [...unescaped].map((c) => c.charCodeAt(0).toString(16).padStart(2, '0')).join('');
}

/** A content stream's text: strings decoded in their font, a space where the text moves or a TJ gap is wide. */
function contentText(content: string, fonts: ReturnType<typeof pageFonts>): string {
  let font = fonts.values().next().value;
  let out = '';
  const token =
    /\/([^\s/<>[\]()]+)\s+[\d.]+\s+Tf|<([0-9a-fA-F\s]*)>|\(((?:\\.|[^\\)])*)\)|(-?[\d.]+)(?=\s*[\]<(-\d])|\b(Td|TD|Tm|T\*|ET)\b/g;
  for (const m of content.matchAll(token)) {
    if (m[1] !== undefined) font = fonts.get(m[1]) ?? font;
    else if (m[2] !== undefined || m[3] !== undefined) {
      const hex = (m[2] ?? literalHex(m[3]!)).replace(/\s/g, '').toLowerCase();
      const digits = font?.digits ?? 2;
      for (let i = 0; i < hex.length; i += digits) out += font?.map.get(hex.slice(i, i + digits)) ?? '';
    } else if (m[4] !== undefined) {
      if (Number(m[4]) < -200) out += ' ';
    } else out += ' ';
  }
  return out;
}

/** The text of each page, in order, its white space collapsed. */
export function pdfPageTexts(pdf: Buffer): string[] {
  const all = objects(pdf);
  const kidsOf = (id: number): number[] => {
    const node = all.get(id)!;
    if (!/\/Type\s*\/Pages\b/.test(node.dict)) return [id];
    const kids = /\/Kids\s*\[([^\]]*)\]/.exec(node.dict)![1]!;
    return [...kids.matchAll(/(\d+) 0 R/g)].flatMap((k) => kidsOf(Number(k[1])));
  };
  const catalog = [...all.values()].find((o) => /\/Type\s*\/Catalog\b/.test(o.dict))!;
  return kidsOf(ref(catalog.dict, 'Pages')!).map((id) => {
    const page = all.get(id)!;
    const fonts = pageFonts(all, page);
    const contents = /\/Contents\s*\[([^\]]*)\]/.exec(page.dict)?.[1] ?? `${ref(page.dict, 'Contents')} 0 R`;
    const text = [...contents.matchAll(/(\d+) 0 R/g)]
      .map((c) => contentText(all.get(Number(c[1]))!.stream!.toString('latin1'), fonts))
      .join(' ');
    return text.replace(/\s+/g, ' ').trim();
  });
}
