import matplotlib.pyplot as plt
import unicycle_control as uc

# The paper's parallel parking: the dynamic controller (Table 1) from (0, 2, 0) at rest.
run = uc.simulate(uc.DynamicModel(), uc.DynamicController(), [0, 2, 0, 0, 0],
                  uc.SimulationOptions(dt=1e-3, duration=30))
print(f"{run.switch_count} switch at t = {run.switch_times} s, final state {run.state[-1]}")

fig, (path, inputs) = plt.subplots(1, 2, figsize=(10, 4))
path.plot(run.state[:, 0], run.state[:, 1])
path.set(xlabel="x [m]", ylabel="y [m]", aspect="equal", title="path")
inputs.plot(run.t, run.command[:, 0], label="F [N]")
inputs.plot(run.t, run.command[:, 1], label="N [N m]")
inputs.set(xlabel="t [s]", title="inputs")
inputs.legend()
fig.savefig("parking.png")
