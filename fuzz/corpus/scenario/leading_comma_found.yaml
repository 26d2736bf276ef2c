, b.aname:ae
na: bn!me~aean
m: b
