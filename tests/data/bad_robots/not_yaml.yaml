# expect: not_yaml.yaml:4:1: invalid YAML: end of map flow not found
name: planar
dh: [ {frame: "1", a: 0.5
