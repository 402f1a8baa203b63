/**
 * Issue 24, item 3: a formula re-typeset at every input of a slider changes a few numbers, not its shape. Patching the
 * shown DOM to the new one (text and attributes where they differ, a node replaced only where the shape differs)
 * leaves the browser to restyle and lay out what changed, not a new tree of a thousand nodes per formula.
 * The result is the new tree exactly: the same nodes, attributes and text, in the same order.
 */

/** Two nodes of one shape: the same kind and, for elements, the same tag in the same namespace. */
const sameShape = (a: Node, b: Node) =>
  a.nodeType === b.nodeType &&
  (a.nodeType !== Node.ELEMENT_NODE ||
    ((a as Element).localName === (b as Element).localName &&
      (a as Element).namespaceURI === (b as Element).namespaceURI));

/** `live`'s attributes made `next`'s: changed ones written, missing ones removed, equal ones left alone. */
function patchAttributes(live: Element, next: Element): void {
  for (const { name } of [...live.attributes]) if (!next.hasAttribute(name)) live.removeAttribute(name);
  for (const { name, value } of next.attributes) if (live.getAttribute(name) !== value) live.setAttribute(name, value);
}

/** Makes `live`'s children equal to `next`'s, moving nodes out of `next` where the shapes differ. */
export function patchChildren(live: Node, next: Node): void {
  const shown = [...live.childNodes];
  const wanted = [...next.childNodes];
  if (shown.length !== wanted.length) {
    live.textContent = '';
    for (const node of wanted) live.appendChild(node);
    return;
  }
  wanted.forEach((node, i) => {
    const old = shown[i]!;
    if (!sameShape(old, node)) live.replaceChild(node, old);
    else if (node.nodeType === Node.ELEMENT_NODE) {
      patchAttributes(old as Element, node as Element);
      patchChildren(old, node);
    } else if (old.nodeValue !== node.nodeValue) old.nodeValue = node.nodeValue;
  });
}
