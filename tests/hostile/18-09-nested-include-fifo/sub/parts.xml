<mujoco>
  <include file="deep.xml"/>
</mujoco>
