// What the page shows of a node's belief: its existence and whether it is
// tentative (below the existence threshold); `retired` nodes (merged into
// another by reconciliation, docs/ingest.md) are treated the same way: faded,
// and hidden by the "tentative / retired" toggle. A node's status is "active"
// or "retired".

export function isUnconfirmed(node) {
  return node.tentative === true || node.status === 'retired';
}

// A [0, 1] existence probability when the node carries one, else null.
export function existence(node) {
  return typeof node.existence === 'number' ? node.existence : null;
}

// The node's "status" line: e.g. "active", "retired", "tentative (existence 0.42)".
export function statusText(node) {
  const parts = [node.tentative === true ? 'tentative' : node.status];
  const e = existence(node);
  if (e !== null) parts.push(`existence ${e.toFixed(2)}`);
  return parts.join(', ');
}
