<?xml version="1.0"?>
<!DOCTYPE LAModule [<!ENTITY x SYSTEM "file:///etc/passwd">]>
<LAModule><Type>&x;</Type></LAModule>
