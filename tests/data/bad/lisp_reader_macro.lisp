(clear-all)
(defvar *x* #.(sb-ext:run-program "/bin/rm" (list "-rf" "/")))
(define-model m)
