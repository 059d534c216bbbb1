(define-model m
  (sgp :rir t :cia nil :crt t :cst t :act t :utility-hook nil :visual-num-finsts 4))
