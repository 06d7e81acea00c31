#pragma once
// `droplab validate [--cases DIR] [--out DIR] [--threads N] [NAME...]`: runs the validation runs
// (app/case/validation_runs.h) and prints the accuracy and timing tables in Markdown.
namespace droplab {

int ValidateCommand(int argc, char** argv);

}  // namespace droplab
