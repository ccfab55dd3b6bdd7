# yaml-language-server: $schema=../../../schemas/fmm-profile.schema.json
# GEO qualification: 100000 s static (the test duration of the spec's ADEV template, so that
# tau reaches 10000 s), X east, Y north, Z up: Earth rate only. Noise coefficients, ADEV and
# PSD templates, bias over T, 24 h bias stability, integrated noise, quantisation, datation.
name: static-28h
role: static
site: {name: Toulouse, latitude: 43.56 deg}
segments:
  - {kind: static, duration: 100000 s}
