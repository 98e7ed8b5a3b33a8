(define (domain painting)
  (:requirements :strips :negative-preconditions)
  (:predicates (painted ?x) (wet))
  (:action paint
    :parameters (?x)
    :precondition (and (not (painted ?x)) (not (wet)))
    :effect (and (painted ?x) (wet)))
  (:action dry
    :parameters ()
    :precondition (wet)
    :effect (not (wet))))
