(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x) :precondition (forall (?y) (exists (?z) (imply (p ?y) (= ?y ?z)))) :effect (p ?x)))
;%%
(define (problem q) (:domain d) (:objects o1 o2) (:init (p o1)) (:goal (forall (?v) (p ?v))))