(define-model m
  (sgp :epl t :pct nil :crt nil :cst t :act t :utility-hook nil :visual-num-finsts 4))
