<mujoco model="biped2d">
  <!-- the biped, included: a change in the included file is a change of the model -->
  <include file="biped2d-body.xml"/>
</mujoco>
