; Optimal cost 3: get-c, make-b, win.
(define (problem alternatives-1)
  (:domain alternatives)
  (:init)
  (:goal (or (won) (and (a) (not (c))))))
