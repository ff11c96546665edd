package macs.ofai.tools;

import java.util.List;

import macs.ofai.learning.parameters.Parameter;
import macs.ofai.learning.parameters.ParameterGroup;

/** The parameters every module accepts, read by ModuleManager rather than by the module. */
public final class ModuleParameters {

    /**
     * {@code AdmittedPackages}: packages, comma- or space-separated, beyond the project's
     * ({@code macs.ofai}) whose classes this config may name (as Type, Partitioner, …) and whose
     * objects may cross RMI into this module's JVM.
     */
    public static final Parameter<List<String>> ADMITTED_PACKAGES = Parameter.list("AdmittedPackages")
            .absentMeans("macs.ofai only")
            .description("packages beyond macs.ofai whose classes the file may name and whose objects may cross "
                    + "RMI into the module's JVM");

    /** The parameters of every module. */
    public static final ParameterGroup COMMON = ParameterGroup.of("Every module", ADMITTED_PACKAGES);

    private ModuleParameters() {
    }
}
