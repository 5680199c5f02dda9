# Flow control of the lockstep: a block has finished every step up to `step`.
Header header
uint64 step
string node
