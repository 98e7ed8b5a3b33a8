; One cube from a shelf to the table. Optimal: move_base, pick, move_base, place = 4.
(define (problem tiago-one-cube)
  (:domain tiago)
  (:objects cube1 shelf table - object
            gripper - arm
            base_shelf base_table - base_pos
            pos_cube1 place1 - arm_pos)
  (:init (arm_at up_pos) (free gripper) (base_at base_table)
         (base_path base_shelf base_table) (base_path base_table base_shelf)
         (base_close_to shelf base_shelf) (base_close_to table base_table)
         (graspable cube1) (attached_to cube1 shelf) (obj_at cube1 pos_cube1)
         (free_pos table place1))
  (:goal (attached_to cube1 table)))
