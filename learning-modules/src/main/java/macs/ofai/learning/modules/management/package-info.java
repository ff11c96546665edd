/**
 * Management of the learning architecture's modules (spec 3.2): reading and validating LAModule
 * config files against {@code dtd/moduleConfig.dtd}, creating a module, starting a registry where
 * none runs, binding and unbinding the module ({@link macs.ofai.learning.modules.management.ModuleManager}).
 */
package macs.ofai.learning.modules.management;
