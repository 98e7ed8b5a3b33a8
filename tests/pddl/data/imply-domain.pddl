(define (domain packing)
  (:requirements :typing :adl)
  (:types item box)
  (:predicates (in ?i - item ?b - box) (wrapped ?i - item) (packed ?b - box))
  (:action wrap
    :parameters (?i - item)
    :precondition (not (wrapped ?i))
    :effect (wrapped ?i))
  (:action pack
    :parameters (?b - box)
    :precondition (forall (?i - item) (imply (in ?i ?b) (wrapped ?i)))
    :effect (packed ?b)))
