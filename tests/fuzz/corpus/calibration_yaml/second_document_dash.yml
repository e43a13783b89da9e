%YAML:1.
----i
-
