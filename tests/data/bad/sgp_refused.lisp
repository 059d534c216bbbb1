(define-model m
  (sgp :rir t :cia nil :crt t :cst t :utility-hook nil :declarative-stuffing t :optimize-visual nil))
