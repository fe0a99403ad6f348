// What the page shows of a node's belief: existence and tentative status come
// from the dedup work (issue 10) when the data has them; `retired` nodes (seen
// too rarely, docs/ingest.md) are treated the same way: faded, and hidden by the
// "tentative / retired" toggle.

export function isUnconfirmed(node) {
  return node.tentative === true || node.status === 'tentative' || node.status === 'retired';
}

// A [0, 1] existence probability when the node carries one, else null.
export function existence(node) {
  return typeof node.existence === 'number' ? node.existence : null;
}

// The node's "status" line: e.g. "active", "retired", "tentative (existence 0.42)".
export function statusText(node) {
  const parts = [node.tentative === true && node.status !== 'tentative' ? 'tentative' : node.status];
  const e = existence(node);
  if (e !== null) parts.push(`existence ${e.toFixed(2)}`);
  return parts.join(', ');
}
