package macs.ofai.tools;

import java.util.Set;

/** Parameter names every module accepts, read by ModuleManager rather than by the module. */
public final class ModuleParameters {

    /**
     * {@code AdmittedPackages}: packages, comma- or space-separated, beyond the project's
     * ({@code macs.ofai}) whose classes this config may name (as Type, Partitioner, …) and whose
     * objects may cross RMI into this module's JVM.
     */
    public static final String ADMITTED_PACKAGES = "AdmittedPackages";

    /** The reserved names. */
    public static final Set<String> RESERVED = Set.of(ADMITTED_PACKAGES);

    private ModuleParameters() {
    }
}
