# expect: the file must hold a YAML map
- local
- two_host
