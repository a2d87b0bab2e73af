// The round trip's judge: recording B (made while `kestrel play` replayed A) must hold A's
// messages: per topic the same count, in the same order, with the same payload bytes; and across
// topics the same order, except between messages A logged less than --same-time-ms apart (published
// at the same moment by different writers, they reach a recorder by different DDS threads).
//   node compare_recordings.js A.mcap B.mcap NODE_MODULES [--same-time-ms 2]
'use strict';
const fs = require('fs');
const path = require('path');

const [a, b, modules, ...rest] = process.argv.slice(2);
const sameTimeMs = rest[0] === '--same-time-ms' ? Number(rest[1]) : 2;
const mcap = require(path.resolve(modules, '@mcap/core'));
const support = require(path.resolve(modules, '@mcap/support'));

// Messages in file order (as recorded, which is the order play publishes them in).
async function messages(file, dh) {
  const buf = fs.readFileSync(file);
  const r = new mcap.McapStreamReader({ decompressHandlers: dh, validateCrcs: true });
  r.append(buf);
  const channels = new Map();
  const out = [];
  for (let rec; (rec = r.nextRecord());) {
    if (rec.type === 'Channel') channels.set(rec.id, rec.topic);
    if (rec.type === 'Message') {
      out.push({ topic: channels.get(rec.channelId), log: rec.logTime, data: Buffer.from(rec.data) });
    }
  }
  if (!r.done()) throw new Error(`${file}: the stream reader did not reach the end`);
  return out;
}

(async () => {
  const dh = await support.loadDecompressHandlers();
  const A = await messages(a, dh);
  const B = await messages(b, dh);
  const failures = [];
  const byTopic = (list) => {
    const m = new Map();
    for (const x of list) m.set(x.topic, [...(m.get(x.topic) || []), x]);
    return m;
  };
  const ta = byTopic(A), tb = byTopic(B);
  for (const [topic, list] of ta) {
    const other = tb.get(topic) || [];
    let same = 0;
    while (same < list.length && same < other.length && list[same].data.equals(other[same].data)) same++;
    const ok = list.length === other.length && same === list.length;
    console.log(`${ok ? 'ok  ' : 'FAIL'} ${topic}: ${list.length} in A, ${other.length} in B, the first ${same} identical`);
    if (!ok) failures.push(topic);
  }
  for (const topic of tb.keys()) if (!ta.has(topic)) failures.push(`${topic} only in B`);
  // Across topics: B must list A's messages in A's order, up to swaps of messages A logged at
  // (nearly) the same time. Each message is identified by its topic and its index on that topic.
  const key = (x, counters) => {
    const i = counters.get(x.topic) || 0;
    counters.set(x.topic, i + 1);
    return `${x.topic}#${i}`;
  };
  const ca = new Map(), cb = new Map();
  const posA = new Map(A.map((x, i) => [key(x, ca), i]));
  const orderB = B.map((x) => posA.get(key(x, cb)));
  let swaps = 0, late = 0;
  for (let i = 1; i < orderB.length; i++) {
    const p = orderB[i - 1], q = orderB[i];
    if (p === undefined || q === undefined || q > p) continue;
    const gapMs = Number(A[p].log - A[q].log) / 1e6;
    if (gapMs < sameTimeMs) swaps++;
    else {
      late++;
      if (late <= 5) failures.push(`B has A's message ${p} (${A[p].topic}) before ${q} (${A[q].topic}), logged ${gapMs.toFixed(1)} ms apart in A`);
    }
  }
  console.log(`${A.length} messages in A, ${B.length} in B; across topics the same order except ${swaps} neighbours ` +
              `A logged less than ${sameTimeMs} ms apart`);
  if (failures.length) {
    for (const f of failures) console.log(`FAIL ${f}`);
    process.exit(1);
  }
  console.log('PASS');
})().catch((e) => { console.log(`FAIL ${e.stack || e}`); process.exit(1); });
