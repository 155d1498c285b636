* An element with an unknown parameter (used by 060-include-error.cir)
Rload out 0 1k power=0.001
