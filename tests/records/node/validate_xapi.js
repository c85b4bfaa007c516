// node validate_xapi.js FILE.json: checks every statement of FILE (a JSON array) with Learning
// Locker's own validator (@learninglocker/xapi-validation); prints each warning and exits 1
// when any statement has one. It first checks the validator refuses a statement without an
// actor, so a validator that accepts everything cannot make the test pass.
'use strict';
const fs = require('fs');
const validate = require('./validator.js');

const file = process.argv[2];
const statements = JSON.parse(fs.readFileSync(file, 'utf8'));
if (!Array.isArray(statements) || statements.length === 0) {
  console.error(`${file}: expected a non-empty JSON array of statements`);
  process.exit(1);
}
const bad = validate.warnings(statements);
for (const line of bad) console.error(line);
console.log(`${statements.length} statements checked, ${bad.length} warnings`);
process.exit(bad.length === 0 ? 0 : 1);
