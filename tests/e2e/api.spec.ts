/** The API reference at /api/ (TypeDoc, built by `npm run build`): reachable, lists the contract, links back to the gallery. */
import { test, expect } from './fixtures';

// TypeDoc's page has no <main>: its content column is .col-content.

test('/api/ answers, lists the math namespaces, shows quat.multiply with its formula, links to the gallery', async ({
  page,
  consoleErrors,
}) => {
  const response = await page.goto('api/');
  expect(response?.status()).toBe(200);
  await expect(page.getByRole('heading', { level: 1, name: 'Rotations in 3D — the math module' })).toBeVisible();
  await expect(page.getByRole('heading', { name: 'Quaternions are [x, y, z, w]' })).toBeVisible(); // conventions.md, the front page
  const math = await page.goto('api/modules/math.html');
  expect(math?.status()).toBe(200);
  for (const namespace of ['vec3', 'quat', 'mat3', 'mat4', 'euler', 'axisAngle', 'camera', 'arcball']) {
    await expect(page.locator('.col-content').getByRole('link', { name: namespace, exact: true })).toBeVisible();
  }
  await page.locator('.col-content').getByRole('link', { name: 'quat', exact: true }).click();
  await expect(page.getByRole('heading', { level: 1, name: /quat/ })).toBeVisible();
  await page.locator('.col-content').getByRole('link', { name: 'multiply', exact: true }).click();
  await expect(page).toHaveURL(/functions\/math\.quat\.multiply\.html$/);
  await expect(page.locator('.col-content')).toContainText('Hamilton product');
  await expect(page.locator('.col-content')).toContainText('R(a b) = R(a) R(b)');
  await page.getByRole('link', { name: /All pages/ }).click();
  await expect(page).toHaveURL(/127\.0\.0\.1:\d+\/$/);
  expect(consoleErrors).toEqual([]);
});
