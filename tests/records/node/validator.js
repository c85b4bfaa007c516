// Learning Locker's xAPI validator over a list of statements: one line per warning
// ("statement 2: statement.result.score.scaled: ..."). Shared by validate_xapi.js and the
// fake LRS. Refuses to run if the validator passes a statement with no actor (a sanity check).
'use strict';
let validator;
try {
  validator = require('@learninglocker/xapi-validation').default;
} catch (e) {
  console.error('tests/records/node: @learninglocker/xapi-validation is not installed (tools/setup runs npm ci there)');
  process.exit(1);
}
if (validator({ verb: { id: 'http://adlnet.gov/expapi/verbs/passed' }, object: { id: 'https://x.invalid/a' } }).length === 0) {
  console.error('the validator accepted a statement without an actor: it checks nothing');
  process.exit(1);
}
exports.warnings = (statements) => {
  const lines = [];
  statements.forEach((s, i) => {
    for (const w of validator(s)) lines.push(`statement ${i}: ${w.path.join('.')}: ${w.name}`);
  });
  return lines;
};
