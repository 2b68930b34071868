# A base file that cannot be read (EIO): once an error without a file or line
# ("basic_filebuf::underflow error reading the file"); now located.
name: unreadable_base
extends: /proc/self/mem
