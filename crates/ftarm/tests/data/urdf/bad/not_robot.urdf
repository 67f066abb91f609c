<?xml version="1.0"?>
<model name="sdf?"><link name="a"/></model>
