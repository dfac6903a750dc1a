a: &x [*x]
[*x]