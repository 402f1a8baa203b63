/**
 * The SCORM package's contents (issue 27), loaded only when the button is pressed (with fflate): the manifest, the
 * self-contained page with the sheet written into it, the zip.
 */
import { sheetKey } from '../../ui/lms';
import { PACKAGE_META, packageContent, type PackageConfig } from './scorm';

/** The page inside the package, and where the built site keeps it (beside the exercises page's folder). */
export const PACKAGE_PAGE = 'exercises.html';
const PACKAGE_SOURCE = '../scorm/exercises.html';

const xml = (text: string) =>
  text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

export type PackageFormat = '1.2' | '2004';

/** What differs between SCORM 1.2's manifest and 2004 4th edition's: namespaces, version, the SCO's attribute. */
const FORMATS = {
  '1.2': {
    namespaces: `xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsproject.org/xsd/imscp_rootv1p1p2 imscp_rootv1p1p2.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd"`,
    version: '1.2',
    scormType: 'adlcp:scormtype',
    // a 1.2 LMS may set passed/failed itself by it (the same rule as the page's)
    passMark: (percent: number) => `\n        <adlcp:masteryscore>${percent}</adlcp:masteryscore>`,
  },
  '2004': {
    namespaces: `xmlns="http://www.imsglobal.org/xsd/imscp_v1p1"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_v1p3"
  xmlns:imsss="http://www.imsglobal.org/xsd/imsss"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsglobal.org/xsd/imscp_v1p1 imscp_v1p1.xsd http://www.adlnet.org/xsd/adlcp_v1p3 adlcp_v1p3.xsd http://www.imsglobal.org/xsd/imsss imsss_v1p0.xsd"`,
    version: '2004 4th Edition',
    scormType: 'adlcp:scormType',
    // the primary objective satisfied by the scaled score (cmi.score.scaled) from the pass mark on
    passMark: (percent: number) => `
        <imsss:sequencing>
          <imsss:objectives>
            <imsss:primaryObjective objectiveID="sheet-pass-mark" satisfiedByMeasure="true">
              <imsss:minNormalizedMeasure>${Math.round(percent * 100) / 10_000}</imsss:minNormalizedMeasure>
            </imsss:primaryObjective>
          </imsss:objectives>
        </imsss:sequencing>`,
  },
} as const;

/**
 * The manifest, SCORM 1.2 or 2004 4th edition: one organization, one item, one SCO resource launching the page;
 * the pass mark as the item's mastery score (1.2) or its primary objective's measure (2004).
 */
export function scormManifest(o: {
  readonly identifier: string;
  readonly title: string;
  readonly passMarkPercent: number | null;
  readonly format?: PackageFormat;
}): string {
  const f = FORMATS[o.format ?? '1.2'];
  const passMark = o.passMarkPercent === null ? '' : f.passMark(o.passMarkPercent);
  return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="${xml(o.identifier)}" version="1.0"
  ${f.namespaces}>
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>${f.version}</schemaversion>
  </metadata>
  <organizations default="sheet-organization">
    <organization identifier="sheet-organization">
      <title>${xml(o.title)}</title>
      <item identifier="sheet-item" identifierref="sheet-resource" isvisible="true">
        <title>${xml(o.title)}</title>${passMark}
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="sheet-resource" type="webcontent" ${f.scormType}="sco" href="${PACKAGE_PAGE}">
      <file href="${PACKAGE_PAGE}"/>
    </resource>
  </resources>
</manifest>
`;
}

/** The self-contained page with the package's sheet in its head (read by `packageHere`), and its language. */
export function packagedPage(html: string, config: PackageConfig, lang: string): string {
  const meta = `<meta name="${PACKAGE_META}" content="${xml(packageContent(config))}">`;
  const withMeta = html.replace(/<head>/i, () => `<head>${meta}`);
  if (withMeta === html) throw new Error('the exercises page has no <head>');
  return withMeta.replace(/<html lang="[^"]*"/i, () => `<html lang="${xml(lang)}"`);
}

/** The zip: the manifest and the page fetched from the built site, the sheet in it. */
export async function buildZip(
  config: PackageConfig,
  title: string,
  lang: string,
  format: PackageFormat = '1.2',
): Promise<Blob> {
  const response = await fetch(new URL(PACKAGE_SOURCE, window.location.href));
  if (!response.ok) throw new Error(`${PACKAGE_SOURCE}: ${response.status}`);
  const html = packagedPage(await response.text(), config, lang);
  const { zipSync, strToU8 } = await import('fflate');
  // one per sheet and seed (an LMS may key what it keeps by it)
  const identifier = `rotations-sheet-${sheetKey(config.sheet, config.seed)}-${config.seed}`;
  const files = {
    'imsmanifest.xml': strToU8(scormManifest({ identifier, title, passMarkPercent: config.passMarkPercent, format })),
    [PACKAGE_PAGE]: strToU8(html),
  };
  return new Blob([zipSync(files, { level: 6 }) as Uint8Array<ArrayBuffer>], { type: 'application/zip' });
}
