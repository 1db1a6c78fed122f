<?xml version="1.0"?>
<model name="not-a-robot"><link name="a"/></model>
