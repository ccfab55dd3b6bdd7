# yaml-language-server: $schema=../../schemas/fmm-profile.schema.json
# One hour static at the site, X east, Y north, Z up: Earth rate only (noise, bias).
name: static-1h
role: static
site: {name: Toulouse, latitude: 43.56 deg}
segments:
  - {kind: static, duration: 3600 s}
