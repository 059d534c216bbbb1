(define-model m
  (chunk-type t1 s1)
  (p p1
     =goal> isa t1 s1 =x
     !eval! (funcall #'eval =x)
     !bind! =z (read-line)
     ==>
     !eval! (setq x 1 *ok* (open "f"))
     !bind! =y (not)
     !output! (=x =y =z)
     !eval! ((lambda () 1))
     !eval! (progn (defvar y) (defparameter *p*))
     !eval! (let ((a 1)) (setq a (+ a unknown)))
     !eval! (defun inner () 1)
     !eval! (dolist (item) item)
     !eval! (my-helper 1 2)))
