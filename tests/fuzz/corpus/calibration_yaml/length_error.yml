%YAML:1.0
-- cols: 3
   :tdd 
   daix
   rows: 1
å  cols: 540. 0. 0. 1.</data><: 12
