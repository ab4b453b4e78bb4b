# no wrenches here

   # nor here
