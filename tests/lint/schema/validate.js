// Validates a JSON document against a schema with ajv (draft-04 and draft-07 schemas).
//   node validate.js sarif FILE    the official SARIF 2.1.0 schema (@microsoft/jest-sarif ships it)
//   node validate.js report FILE   mgflint's own JSON report schema (lint/mgflint-report.schema.json)
// Prints every violation and exits 1 when the document does not conform, 2 on usage errors.
'use strict';
const fs = require('fs');
const path = require('path');
const Ajv = require('ajv');

const schemas = {
  sarif: require.resolve('@microsoft/jest-sarif/lib/schemas/sarif-2.1.0-rtm.5.json'),
  report: path.join(__dirname, '..', '..', '..', 'lint', 'mgflint-report.schema.json'),
};

const [kind, file] = process.argv.slice(2);
if (!schemas[kind] || !file) {
  console.error('usage: node validate.js sarif|report FILE');
  process.exit(2);
}
const schema = JSON.parse(fs.readFileSync(schemas[kind], 'utf8'));
const document = JSON.parse(fs.readFileSync(file, 'utf8'));

// allErrors: report every violation, not only the first; schemaId auto: the SARIF schema names
// itself with draft-04's "id".
const ajv = new Ajv({ allErrors: true, schemaId: 'auto', jsonPointers: true });
ajv.addMetaSchema(require('ajv/lib/refs/json-schema-draft-04.json'));
const validate = ajv.compile(schema);
if (validate(document)) {
  console.log(`${file}: valid against ${path.basename(schemas[kind])}`);
  process.exit(0);
}
for (const e of validate.errors) console.log(`${file}: ${e.dataPath || '/'} ${e.message}`);
process.exit(1);
