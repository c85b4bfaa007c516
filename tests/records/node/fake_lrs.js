// node fake_lrs.js PORT_FILE: a Learning Record Store stand-in on 127.0.0.1 for one request.
// It checks what `pourlab records export --lrs` sends -- POST /statements, the header
// X-Experience-API-Version: 1.0.3, JSON, basic auth equal to $EXPECT_KEY:$EXPECT_SECRET -- and
// every statement with the validator; answers 200 with the ids (401 for wrong credentials,
// 400 for anything else wrong), writes the port it listens on to PORT_FILE, and exits 0 when
// the request was right, 1 otherwise.
'use strict';
const http = require('http');
const fs = require('fs');
const validate = require('./validator.js');

const expected = 'Basic ' + Buffer.from(`${process.env.EXPECT_KEY}:${process.env.EXPECT_SECRET}`).toString('base64');
const server = http.createServer((req, res) => {
  let body = '';
  req.on('data', (chunk) => { body += chunk; });
  req.on('end', () => {
    const problems = [];
    if (req.method !== 'POST') problems.push(`method ${req.method}, expected POST`);
    if (req.url !== '/statements') problems.push(`path ${req.url}, expected /statements`);
    if (req.headers['x-experience-api-version'] !== '1.0.3') problems.push('no X-Experience-API-Version: 1.0.3');
    if (!String(req.headers['content-type']).startsWith('application/json')) problems.push('not application/json');
    let code = 200;
    if (req.headers.authorization !== expected) {
      problems.push('wrong or missing basic auth');
      code = 401;
    }
    let statements = [];
    try {
      statements = JSON.parse(body);
      if (!Array.isArray(statements)) throw new Error('not an array');
    } catch (e) {
      problems.push(`body: ${e.message}`);
    }
    problems.push(...validate.warnings(statements));
    if (problems.length && code === 200) code = 400;
    res.writeHead(code, { 'Content-Type': 'application/json', 'X-Experience-API-Version': '1.0.3' });
    res.end(JSON.stringify(code === 200 ? statements.map((s) => s.id) : { problems }));
    for (const p of problems) console.error(p);
    console.log(`${statements.length} statements received, ${problems.length} problems`);
    server.close(() => process.exit(problems.length === 0 ? 0 : 1));
  });
});
server.listen(0, '127.0.0.1', () => fs.writeFileSync(process.argv[2], String(server.address().port)));
setTimeout(() => { console.error('no request within 60 s'); process.exit(1); }, 60000).unref();
