import { describe, expect, it } from 'vitest';
import { DOMParser } from '@xmldom/xmldom';
import { zipName } from '../../src/pages/exercises/package';
import { packagedPage, scormManifest, PACKAGE_PAGE } from '../../src/pages/exercises/package-zip';
import {
  onlineHref,
  packageContent,
  readPackageConfig,
  readPassMark,
  PACKAGE_META,
} from '../../src/pages/exercises/scorm';
import { EXERCISES } from '../../src/exercises';

const [A, B] = EXERCISES.map((e) => e.id) as [string, string];
const FORMATS = {
  '1.2': {
    cp: 'http://www.imsproject.org/xsd/imscp_rootv1p1p2',
    adlcp: 'http://www.adlnet.org/xsd/adlcp_rootv1p2',
    version: '1.2',
    scormType: 'scormtype',
  },
  '2004': {
    cp: 'http://www.imsglobal.org/xsd/imscp_v1p1',
    adlcp: 'http://www.adlnet.org/xsd/adlcp_v1p3',
    version: '2004 4th Edition',
    scormType: 'scormType',
  },
} as const;
const IMSSS = 'http://www.imsglobal.org/xsd/imsss';

type El = ReturnType<Document['createElement']>;
/** The one child element of `parent` named so (the schema's elements are each in their place, not anywhere below). */
function one(parent: El, ns: string, name: string): El {
  const found = [...(parent.childNodes as unknown as El[])].filter(
    (n) => n.nodeType === 1 && n.namespaceURI === ns && n.localName === name,
  );
  expect(found.length, name).toBe(1);
  return found[0]!;
}

describe('the SCORM manifest, 1.2 and 2004 4th edition', () => {
  for (const format of ['1.2', '2004'] as const)
    it(`${format}: what its schema requires: metadata, a default organization with an item, a SCO resource with href`, () => {
      const { cp, adlcp, version, scormType } = FORMATS[format];
      const text = scormManifest({
        identifier: 'rotations-sheet-7-2',
        title: 'Sheet <2> & “seed” 7',
        passMarkPercent: 80,
        format,
      });
      const errors: string[] = [];
      const doc = new DOMParser({ onError: (level, msg) => void errors.push(`${level}: ${msg}`) }).parseFromString(
        text,
        'text/xml',
      );
      expect(errors).toEqual([]);
      const root = doc.documentElement! as unknown as El;
      expect([root.namespaceURI, root.localName, root.getAttribute('identifier')]).toEqual([
        cp,
        'manifest',
        'rotations-sheet-7-2',
      ]);
      const metadata = one(root, cp, 'metadata');
      expect(one(metadata, cp, 'schema').textContent).toBe('ADL SCORM');
      expect(one(metadata, cp, 'schemaversion').textContent).toBe(version);
      const organizations = one(root, cp, 'organizations');
      const organization = one(organizations, cp, 'organization');
      expect(organizations.getAttribute('default')).toBe(organization.getAttribute('identifier'));
      expect(one(organization, cp, 'title').textContent).toBe('Sheet <2> & “seed” 7');
      const item = one(organization, cp, 'item');
      expect(one(item, cp, 'title').textContent).toBe('Sheet <2> & “seed” 7');
      const resource = one(one(root, cp, 'resources'), cp, 'resource');
      expect(item.getAttribute('identifierref')).toBe(resource.getAttribute('identifier'));
      if (format === '1.2') expect(one(item, adlcp, 'masteryscore').textContent).toBe('80');
      else {
        const objective = one(one(one(item, IMSSS, 'sequencing'), IMSSS, 'objectives'), IMSSS, 'primaryObjective');
        expect(objective.getAttribute('satisfiedByMeasure')).toBe('true');
        expect(one(objective, IMSSS, 'minNormalizedMeasure').textContent).toBe('0.8');
      }
      expect(resource.getAttributeNS(adlcp, scormType)).toBe('sco');
      expect(resource.getAttribute('type')).toBe('webcontent');
      expect(resource.getAttribute('href')).toBe(PACKAGE_PAGE);
      expect(one(resource, cp, 'file').getAttribute('href')).toBe(PACKAGE_PAGE);
      // identifiers are XML IDs: unique; no pass mark, no mastery score nor objective
      const ids = [organization, item, resource].map((e) => e.getAttribute('identifier'));
      expect(new Set(ids).size).toBe(3);
      expect(scormManifest({ identifier: 'x', title: 't', passMarkPercent: null, format })).not.toMatch(
        /masteryscore|imsss:sequencing/,
      );
    });
});

describe('the packaged page and its config', () => {
  const config = {
    sheet: [A, B],
    seed: 42,
    passMarkPercent: 75,
    solutions: false,
    site: 'https://example.org/rotations/',
  };
  it('writes the sheet, seed and pass mark into the head, and the language on <html>; they read back', () => {
    const html = '<!doctype html><html lang="en"><head><meta charset="utf-8"></head><body></body></html>';
    const page = packagedPage(html, config, 'fr');
    expect(page).toContain(
      `<html lang="fr"><head><meta name="${PACKAGE_META}" content="sheet=${A},${B}&amp;seed=42&amp;pass=75&amp;site=https%3A%2F%2Fexample.org%2Frotations%2F">`,
    );
    expect(readPackageConfig(packageContent(config))).toEqual(config);
    expect(readPackageConfig(packageContent({ ...config, passMarkPercent: null }))).toEqual({
      ...config,
      passMarkPercent: null,
    });
    // the solutions, off unless the lecturer let them in; a pass mark of 0 or with decimals reads back
    expect(packageContent({ ...config, solutions: true })).toContain('&solutions=1');
    expect(readPackageConfig(packageContent({ ...config, solutions: true, passMarkPercent: 50.5 }))).toEqual({
      ...config,
      solutions: true,
      passMarkPercent: 50.5,
    });
    expect(readPackageConfig(packageContent({ ...config, passMarkPercent: 0 }))?.passMarkPercent).toBe(0);
    expect(() => packagedPage('<html></html>', config, 'en')).toThrow();
    // the concept pages, not in the zip, are the online site's
    expect(onlineHref('./euler.html?lang=fr&euler=10,20,30', config.site)).toBe(
      'https://example.org/rotations/euler/?lang=fr&euler=10,20,30',
    );
    expect(onlineHref('./index.html?lang=en', config.site)).toBe('https://example.org/rotations/?lang=en');
  });
  it('a config that is not one is none: no known exercise, a bad seed, a bad pass mark', () => {
    expect(readPackageConfig('sheet=nope&seed=1')).toBeNull();
    expect(readPackageConfig(`sheet=${A}&seed=0`)).toBeNull();
    expect(readPackageConfig(`sheet=${A}&seed=1&pass=101`)).toBeNull();
    expect(readPackageConfig(`sheet=${A},nope&seed=1`)).toEqual({
      sheet: [A],
      seed: 1,
      passMarkPercent: null,
      solutions: false,
      site: null,
    });
    expect(readPackageConfig(`sheet=${A}&seed=1&site=javascript:alert(1)`)?.site).toBeNull();
  });
  it('the pass mark as typed (0 to 100, 2 decimals, SCORM’s range), the zip’s name', () => {
    const typed = ['', ' 80 ', '80 %', '80%', '0', '8.5', '50,25', '100', '100.01', '101', '-1', '1e2', 'NaN', '8.555'];
    expect(typed.map(readPassMark)).toEqual([
      null,
      80,
      80,
      80,
      0,
      8.5,
      50.25,
      100,
      undefined,
      undefined,
      undefined,
      undefined,
      undefined,
      undefined,
    ]);
    expect(zipName('feuille-3-exercices-tirage-42')).toBe('feuille-3-exercices-tirage-42.zip');
    expect(zipName('Feuille d’exercices : é')).toBe('feuille-d-exercices-e.zip');
  });
});
