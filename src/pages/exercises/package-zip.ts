/**
 * The SCORM package's contents (issue 27), loaded only when the button is pressed (with fflate): the manifest, the
 * self-contained page with the sheet written into it, the zip.
 */
import { PACKAGE_META, packageContent, type PackageConfig } from './scorm';

/** The page inside the package, and where the built site keeps it (beside the exercises page's folder). */
export const PACKAGE_PAGE = 'exercises.html';
const PACKAGE_SOURCE = '../scorm/exercises.html';

const xml = (text: string) =>
  text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/**
 * SCORM 1.2's manifest: one organization, one item, one SCO resource launching the page. The pass mark is also
 * the item's `adlcp:masteryscore`, by which a 1.2 LMS may set passed/failed itself (the same rule as the page's).
 */
export function scormManifest(o: {
  readonly identifier: string;
  readonly title: string;
  readonly passMarkPercent: number | null;
}): string {
  const mastery =
    o.passMarkPercent === null ? '' : `\n        <adlcp:masteryscore>${o.passMarkPercent}</adlcp:masteryscore>`;
  return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="${xml(o.identifier)}" version="1.0"
  xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsproject.org/xsd/imscp_rootv1p1p2 imscp_rootv1p1p2.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
  <organizations default="sheet-organization">
    <organization identifier="sheet-organization">
      <title>${xml(o.title)}</title>
      <item identifier="sheet-item" identifierref="sheet-resource" isvisible="true">
        <title>${xml(o.title)}</title>${mastery}
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="sheet-resource" type="webcontent" adlcp:scormtype="sco" href="${PACKAGE_PAGE}">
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
export async function buildZip(config: PackageConfig, title: string, lang: string): Promise<Blob> {
  const response = await fetch(new URL(PACKAGE_SOURCE, window.location.href));
  if (!response.ok) throw new Error(`${PACKAGE_SOURCE}: ${response.status}`);
  const html = packagedPage(await response.text(), config, lang);
  const { zipSync, strToU8 } = await import('fflate');
  const identifier = `rotations-sheet-${config.seed}-${config.sheet.length}`;
  const files = {
    'imsmanifest.xml': strToU8(scormManifest({ identifier, title, passMarkPercent: config.passMarkPercent })),
    [PACKAGE_PAGE]: strToU8(html),
  };
  return new Blob([zipSync(files, { level: 6 }) as Uint8Array<ArrayBuffer>], { type: 'application/zip' });
}
