"""CITATION.cff parses as YAML, carries the keys CFF 1.2.0 requires (cff-version, message, title,
authors, each author with a name or family-names) and the build's version."""
import sys

import yaml

path, version = sys.argv[1], sys.argv[2]
cff = yaml.safe_load(open(path))
ok = True
for key in ("cff-version", "message", "title", "authors"):
    if not cff.get(key):
        print(f"FAIL: {path} lacks '{key}'"); ok = False
if str(cff.get("cff-version")) != "1.2.0":
    print(f"FAIL: cff-version {cff.get('cff-version')!r}, expected 1.2.0"); ok = False
for author in cff.get("authors") or []:
    if not (author.get("name") or author.get("family-names")):
        print(f"FAIL: an author without a name: {author}"); ok = False
if str(cff.get("version")) != version:
    print(f"FAIL: CITATION.cff version {cff.get('version')!r}, the build's {version}"); ok = False
for ref in cff.get("references") or []:
    if not (ref.get("type") and ref.get("title") and ref.get("authors")):
        print(f"FAIL: a reference without type, title or authors: {ref.get('title')}"); ok = False
print("ok: CITATION.cff (version %s)" % version if ok else "FAIL")
sys.exit(0 if ok else 1)
