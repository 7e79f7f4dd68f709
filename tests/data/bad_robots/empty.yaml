# expect: empty.yaml:1:1: the file must hold a YAML map
