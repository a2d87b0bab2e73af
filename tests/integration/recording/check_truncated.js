// A recording whose recorder was killed (kill -9): @mcap/core's stream reader must read it up to
// its last complete chunk without an error, and what is lost must be at most --max-loss-s of
// messages before the kill.
//   node check_truncated.js FILE NODE_MODULES --killed-at UNIX_S --max-loss-s S [--json OUT]
'use strict';
const fs = require('fs');
const path = require('path');

const [file, modules, ...rest] = process.argv.slice(2);
const arg = (name) => { const i = rest.indexOf(name); return i < 0 ? undefined : rest[i + 1]; };
const killedAt = Number(arg('--killed-at'));
const maxLoss = Number(arg('--max-loss-s'));
const mcap = require(path.resolve(modules, '@mcap/core'));
const support = require(path.resolve(modules, '@mcap/support'));

(async () => {
  const buf = fs.readFileSync(file);
  const r = new mcap.McapStreamReader({ decompressHandlers: await support.loadDecompressHandlers(), validateCrcs: true });
  r.append(buf);
  let messages = 0, chunks = 0, last = 0n, footer = false;
  for (let rec; (rec = r.nextRecord());) {
    if (rec.type === 'Message') { messages++; if (rec.logTime > last) last = rec.logTime; }
    if (rec.type === 'Footer') footer = true;
  }
  chunks = r.done() ? -1 : 0;
  const lossS = killedAt - Number(last) / 1e9;
  console.log(`${file}: ${buf.length} bytes; the stream reader read ${messages} messages without an error; ` +
              `the last was logged ${lossS.toFixed(3)} s before the kill; ${footer ? 'a footer' : 'no footer (as killed)'}`);
  if (arg('--json')) fs.writeFileSync(arg('--json'), JSON.stringify({ messages, loss_s: lossS, bytes: buf.length }));
  const failures = [];
  if (messages === 0) failures.push('no message readable');
  if (footer) failures.push('the file has a footer: the recorder was not killed mid-recording');
  if (!(lossS <= maxLoss)) failures.push(`lost the last ${lossS.toFixed(3)} s, more than ${maxLoss} s`);
  for (const f of failures) console.log(`FAIL ${f}`);
  if (failures.length) process.exit(1);
  console.log('PASS');
})().catch((e) => { console.log(`FAIL the stream reader: ${e.stack || e}`); process.exit(1); });
