(defun near (a b) (- (abs (- a b))))
(define-model m
  (sgp :sim-hook near)
  (sgp :sim-hook far)
  (sgp :sim-hook 3)
  (sgp :sim-hook "a-command" :cache-sim-hook-results t))
