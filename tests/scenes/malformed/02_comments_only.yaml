# nothing but a comment
   
