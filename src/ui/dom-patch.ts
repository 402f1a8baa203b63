/**
 * Issue 24, item 3: a formula re-typeset at every input of a slider changes a few numbers, not its shape. Patching the
 * shown DOM to the new one (text and attributes where they differ, a node replaced only where the shape differs)
 * leaves the browser to restyle and lay out what changed, not a new tree of a thousand nodes per formula.
 * The result is the new tree exactly: the same elements, attributes and text, in the same order.
 */

/** Two nodes of one shape: the same kind and, for elements, the same tag in the same namespace. */
const sameShape = (a: Node, b: Node) =>
  a.nodeType === b.nodeType &&
  (a.nodeType !== Node.ELEMENT_NODE ||
    ((a as Element).localName === (b as Element).localName &&
      (a as Element).namespaceURI === (b as Element).namespaceURI));

/** `live`'s attributes made `next`'s: changed ones written, missing ones removed (read by name: no Attr nodes made). */
function patchAttributes(live: Element, next: Element): void {
  const names = next.getAttributeNames();
  for (const name of names) {
    const value = next.getAttribute(name)!;
    if (live.getAttribute(name) !== value) live.setAttribute(name, value);
  }
  if (live.attributes.length === names.length) return;
  for (const name of live.getAttributeNames()) if (!next.hasAttribute(name)) live.removeAttribute(name);
}

/** Makes `live`'s children equal to `next`'s, moving nodes out of `next` where the shapes differ. */
export function patchChildren(live: Node, next: Node): void {
  if (live.childNodes.length !== next.childNodes.length) {
    live.textContent = '';
    while (next.firstChild) live.appendChild(next.firstChild);
    return;
  }
  for (let old = live.firstChild, node = next.firstChild; old && node;) {
    const [oldAfter, nodeAfter] = [old.nextSibling, node.nextSibling]; // before `node` may move
    // a part of the formula that did not change (most of it) is compared natively, in one call
    if (old.isEqualNode(node)) {
      // nothing to write
    } else if (!sameShape(old, node)) live.replaceChild(node, old);
    else if (node.nodeType === Node.ELEMENT_NODE) {
      patchAttributes(old as Element, node as Element);
      patchChildren(old, node);
    } else old.nodeValue = node.nodeValue;
    [old, node] = [oldAfter, nodeAfter];
  }
}
