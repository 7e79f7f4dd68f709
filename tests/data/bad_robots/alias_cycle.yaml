# expect: alias_cycle.yaml:2:1: has a key that is not a plain name
&loop {*loop : 1, name: planar}
