// Validate YAML or JSON files against a JSON Schema with ajv in strict mode, draft 2020-12.
// Usage: node ajv-validate.mjs SCHEMA FILE...; one line per error; exit 0 clean, 1 errors,
// 2 when strict mode refuses to compile the schema.
import Ajv2020 from "ajv/dist/2020.js";
import addFormats from "ajv-formats";
import { readFileSync } from "node:fs";
import YAML from "yaml";

const [schemaFile, ...files] = process.argv.slice(2);
const ajv = new Ajv2020({ strict: true, allErrors: true });
addFormats.default(ajv);
let validate;
try {
  validate = ajv.compile(JSON.parse(readFileSync(schemaFile, "utf8")));
} catch (error) {
  console.log(`${schemaFile}: schema refused: ${error.message}`);
  process.exit(2);
}
let failed = false;
for (const file of files) {
  if (!validate(YAML.parse(readFileSync(file, "utf8")))) {
    failed = true;
    for (const error of validate.errors) {
      console.log(`${file}: ${error.instancePath || "/"} ${error.message}`);
    }
  }
}
process.exit(failed ? 1 : 0);
